# Contact geometry of ellipsoids, spheres and planes against closed forms and
# independent brute force (brute_force.cpp calls none of the code under test).
ovoid_add_test(test_contact_geometry
  SOURCES test_contact_pairs.cpp test_contact_closed_forms.cpp test_contact_fast_paths.cpp test_cylinder_contact.cpp
          brute_force.cpp
  LABELS unit)
target_include_directories(test_contact_geometry PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
