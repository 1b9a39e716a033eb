# Header-only code shared by the contact models (kinematics at a contact,
# tangential history, rolling friction, per type-pair constants). Not a plugin.
add_library(ovoid_contact_common INTERFACE)
target_include_directories(ovoid_contact_common INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ovoid_contact_common INTERFACE ovoid_kernel OpenMP::OpenMP_CXX)
