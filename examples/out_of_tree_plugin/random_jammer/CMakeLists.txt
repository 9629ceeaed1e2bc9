# libgig-random-jammer.so: an attacker of the MAS game, so it links gig::mas.
gig_add_plugin(NAME random-jammer KIND follower
  SOURCES random_jammer.cpp
  LIBS gig::mas)
