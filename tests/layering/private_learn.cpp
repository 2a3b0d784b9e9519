// Must not compile with the exported include paths: a private header of heed_learn.
#include "learn/tables.hpp"
