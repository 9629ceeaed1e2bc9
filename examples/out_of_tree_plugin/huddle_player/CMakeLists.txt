# libgig-huddle.so: a player of the MAS game, so it links gig::mas.
gig_add_plugin(NAME huddle KIND player
  SOURCES huddle_player.cpp
  LIBS gig::mas)
