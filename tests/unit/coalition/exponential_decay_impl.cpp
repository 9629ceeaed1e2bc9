// gig_mas does not contain the weight-function plugin; compile the paper's
// weight into the test executable from its source (as the MAS unit tests do).
#include "../../../games/mas_connectivity/src/exponential_decay.cpp"
