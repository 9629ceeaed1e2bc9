// The library the suite links does not contain the weight-function plugin;
// compile the paper's weight into the test executable from its source.
#include "../../../games/mas_connectivity/src/exponential_decay.cpp"
