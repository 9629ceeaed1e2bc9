add_library(gig_jamming_impl STATIC
  spectral_bounds.cpp cut_resolvent.cpp single_link_resolvent.cpp cut_search.cpp disconnecting_cut.cpp link_detours.cpp
  target_set.cpp
  jamming_attacker.cpp jamming_exact.cpp jamming_greedy.cpp)
target_include_directories(gig_jamming_impl PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(gig_jamming_impl PUBLIC gig_mas)
gig_add_plugin(NAME gig_jamming KIND follower SOURCES plugin_manifest.cpp LIBS gig_jamming_impl)
