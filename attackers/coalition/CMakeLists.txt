add_library(gig_coalition_impl STATIC
  coalition_member.cpp joint_cut.cpp team_rule.cpp nash_rule.cpp attack_coalition.cpp)
target_include_directories(gig_coalition_impl PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(gig_coalition_impl PUBLIC gig_mas)
gig_add_plugin(NAME gig_coalition KIND follower SOURCES plugin_manifest.cpp LIBS gig_coalition_impl)
