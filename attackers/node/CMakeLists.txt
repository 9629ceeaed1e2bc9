add_library(gig_node_attack_impl STATIC
  attack_graph.cpp removal_bounds.cpp robot_search.cpp mixed_search.cpp)
target_include_directories(gig_node_attack_impl PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# The jamming attacker's spectra on 1⊥, subset enumeration and tie rule.
target_link_libraries(gig_node_attack_impl PUBLIC gig_mas gig_jamming_impl)
