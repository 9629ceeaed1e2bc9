add_library(gig_node_attack_impl STATIC
  attack_graph.cpp removal_bounds.cpp robot_search.cpp mixed_search.cpp
  robot_targets.cpp attack_costs.cpp network_attacker.cpp robot_attackers.cpp mixed_attacker.cpp)
target_include_directories(gig_node_attack_impl PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# The jamming attacker's spectra on 1⊥, subset enumeration, tie tolerance and link targets.
target_link_libraries(gig_node_attack_impl PUBLIC gig_mas gig_jamming_impl)
gig_add_plugin(NAME gig_node_attack KIND follower SOURCES plugin_manifest.cpp LIBS gig_node_attack_impl)
