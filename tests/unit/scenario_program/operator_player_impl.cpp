// gig_mas does not contain the operator player plugin: compile it into the
// test executable from its source, as the MAS unit tests do.
#include "../../../games/mas_connectivity/src/operator_player.cpp"
