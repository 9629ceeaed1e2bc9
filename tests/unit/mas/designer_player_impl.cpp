// gig_mas does not contain the designer player plugin; compile it into the
// test executable from its source (the designer tests use it).
#include "../../../games/mas_connectivity/src/designer_player.cpp"
