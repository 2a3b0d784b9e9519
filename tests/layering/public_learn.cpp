// Compiles with only heed_core's and heed_learn's exported include paths: a public header.
#include "heed/learn/learner.hpp"
