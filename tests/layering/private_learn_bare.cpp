// Must not compile with the exported include paths: the same private header by its name.
#include "tables.hpp"
