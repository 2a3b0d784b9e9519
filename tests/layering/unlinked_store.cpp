// Must not compile with heed_core's and heed_learn's exported include paths: the public
// header of a library they do not link (heed_store sits above heed_learn).
#include "heed/store.hpp"
