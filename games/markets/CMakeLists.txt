# The markets game family: gig_markets_impl (model, game, firm, follower; a
# static library that the tests link directly) and the plugin library
# libgig-markets.so (the manifest). Best responses are solved by whichever
# NLP solver the document configures (solver: {plugin: ipopt}).
add_library(gig_markets_impl STATIC
  src/market.cpp src/market_game.cpp src/firm_program.cpp src/firm_player.cpp
  src/market_follower.cpp)
target_include_directories(gig_markets_impl
  PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(gig_markets_impl PUBLIC gig::framework)
set_target_properties(gig_markets_impl PROPERTIES
  POSITION_INDEPENDENT_CODE ON
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON)

gig_add_plugin(NAME gig_markets KIND game player follower SOURCES src/plugin_manifest.cpp LIBS gig_markets_impl)
