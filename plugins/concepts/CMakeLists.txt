gig_add_plugin(NAME gig_concepts KIND concept SOURCES nash/nash.cpp nash/safeguard.cpp stackelberg/stackelberg.cpp
  stackelberg/reaction.cpp stackelberg/lead_game.cpp manifest.cpp)
target_include_directories(gig_concepts PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
