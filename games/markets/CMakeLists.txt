# The markets game family: the library gig::markets (libgig-markets-family.so:
# model, game, firm player, follower firm, regulator; installed with its
# headers, so that an out-of-tree market plugin links it) and the plugin library
# libgig-markets.so (the manifest). Best responses are solved by the
# configured nonlinear solver (the family's default: ipopt).
add_library(gig_markets_family SHARED
  src/market.cpp src/market_game.cpp src/market_perturbation.cpp src/firm_program.cpp src/firm_player.cpp
  src/firm_certificate.cpp src/firm_decisions.cpp
  src/market_follower.cpp src/regulator.cpp)
target_include_directories(gig_markets_family PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(gig_markets_family PUBLIC gig::framework)
set_target_properties(gig_markets_family PROPERTIES OUTPUT_NAME gig-markets-family)
add_library(gig::markets ALIAS gig_markets_family)  # the name users link, in the tree and installed

gig_add_plugin(NAME gig_markets KIND game player follower SOURCES src/plugin_manifest.cpp
  LIBS gig_markets_family)

# The instance generator `markets` (kind generator): random linear markets
# written as complete configs (`gig generate markets`).
add_library(gig_markets_generator_impl STATIC src/generator/market_generator.cpp)
target_include_directories(gig_markets_generator_impl PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src/generator)
target_link_libraries(gig_markets_generator_impl PUBLIC gig::framework)
gig_add_plugin(NAME gig_markets_generator KIND generator SOURCES src/generator/plugin_manifest.cpp
  LIBS gig_markets_generator_impl)
