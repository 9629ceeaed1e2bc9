# Realised attacks on the MAS network (plugins of kind "event"): jamming,
# GPS spoofing, robot failure.
add_library(gig_events_impl STATIC
  robot_choice.cpp offset_distribution.cpp jamming_event.cpp gps_spoofing.cpp robot_failure.cpp)
target_include_directories(gig_events_impl PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(gig_events_impl PUBLIC gig_mas)
gig_add_plugin(NAME gig_events KIND event SOURCES plugin_manifest.cpp LIBS gig_events_impl)
