# What several drag laws share (header-only): Reynolds number, Di Felice's
# voidage function, K from C_D, the Ergun and Wen-Yu closures, and the batch
# loop every law plugin runs. Not a plugin itself: the drag plugins link it.
add_library(ovoid_drag_common INTERFACE)
target_include_directories(ovoid_drag_common INTERFACE ${CMAKE_CURRENT_SOURCE_DIR})
