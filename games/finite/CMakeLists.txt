# The finite (normal-form) game family: games given by payoff tables, their
# mixed profiles, Nash equilibria of bimatrix games (all extreme equilibria,
# Lemke–Howson), Stackelberg commitment (one LP per follower reply, solved by
# any gig::Solver) and learning dynamics. Numerics only: no plugin interface
# is used (docs/finite.md).
add_library(gig_finite SHARED
  src/normal_form.cpp src/game_generators.cpp src/textbook_games.cpp
  src/mixed_profile.cpp src/polytope_vertices.cpp src/best_response_polytope.cpp
  src/bitset_table.cpp src/pivoting_vertices.cpp
  src/equilibrium_enumeration.cpp src/lemke_howson.cpp src/lp_polish.cpp src/stackelberg_commitment.cpp
  src/security_game.cpp src/learning_dynamics.cpp src/memory_plan.cpp
  # A leader over a game of followers: their pure equilibria, its commitment.
  src/pure_equilibria.cpp src/followers_commitment.cpp
  # The game as composed from YAML (its state, moves and replies are public,
  # so that out-of-tree plugins of the family can use them).
  src/finite_game.cpp src/finite_model_reader.cpp src/best_reply.cpp src/finite_state_record.cpp)
target_include_directories(gig_finite PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(gig_finite PUBLIC gig::framework)
set_target_properties(gig_finite PROPERTIES OUTPUT_NAME gig-finite)
# Calls inside the library to its own functions (its templates' copies of
# Eigen, nlohmann and std code included) bound when it is linked, not looked
# up by the dynamic loader at each one's first call: a finite run, which loads
# it, took 0.4 ms less (docs/performance.md, "Finite games: all equilibria
# against lrsnash", third round). Its data, and what other libraries and
# plugins call, are bound as before.
include(CheckLinkerFlag)
check_linker_flag(CXX "-Wl,-Bsymbolic-functions" GIG_LINKER_HAS_BSYMBOLIC_FUNCTIONS)
if(GIG_LINKER_HAS_BSYMBOLIC_FUNCTIONS)
  target_link_options(gig_finite PRIVATE "-Wl,-Bsymbolic-functions")
endif()
add_library(gig::finite ALIAS gig_finite)  # the name users link, in the tree and installed

# The finite family as plugins (docs/finite.md, "Plugins"): gig_finite_plugins_impl
# (a static library that tests may link) and libgig-finite-plugins.so.
add_library(gig_finite_plugins_impl STATIC
  src/plugins/finite_player.cpp src/plugins/finite_follower.cpp src/plugins/fictitious_play.cpp
  src/plugins/all_equilibria.cpp src/plugins/lemke_howson_concept.cpp src/plugins/equilibrium_step.cpp
  src/plugins/pure_nash_concept.cpp src/plugins/finite_leader.cpp)
target_include_directories(gig_finite_plugins_impl PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src/plugins)
target_link_libraries(gig_finite_plugins_impl PUBLIC gig_finite gig::framework)
set_target_properties(gig_finite_plugins_impl PROPERTIES
  POSITION_INDEPENDENT_CODE ON
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON)
gig_add_plugin(NAME gig_finite_plugins KIND game player follower concept
  SOURCES src/plugins/plugin_manifest.cpp LIBS gig_finite_plugins_impl)
