#pragma once
// One line per mutant file, grouped by what the mutation touches.
#include "tests/mutants/endpoint_mutants.hpp"
#include "tests/mutants/los_test_mutants.hpp"
#include "tests/mutants/matrix_mutants.hpp"
