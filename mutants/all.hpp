#pragma once
// One line per mutant file, grouped by what the mutation touches.
#include "mutants/endpoint_mutants.hpp"
#include "mutants/los_test_mutants.hpp"
#include "mutants/matrix_mutants.hpp"
