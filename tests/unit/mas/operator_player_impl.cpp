// gig_mas does not contain the operator player plugin either; compile it
// into the test executable from its source (the realised-attack tests use it).
#include "../../../games/mas_connectivity/src/operator_player.cpp"
