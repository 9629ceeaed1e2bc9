# libgig-logit.so: a player of the finite game family, so it links gig::finite.
gig_add_plugin(NAME logit KIND player SOURCES logit_player.cpp LIBS gig::finite)
