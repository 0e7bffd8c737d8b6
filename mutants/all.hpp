#pragma once
// One line per mutant file, grouped by what the mutation touches.
#include "mutants/endpoint_mutants.hpp"
#include "mutants/flight_mutants.hpp"
#include "mutants/los_test_mutants.hpp"
#include "mutants/matrix_mutants.hpp"
#include "mutants/rewrite_mutants.hpp"
// The second list: benign candidates, which must not be caught.
#include "mutants/benign_endpoints.hpp"
#include "mutants/benign_flight.hpp"
#include "mutants/benign_los_tests.hpp"
#include "mutants/benign_matrices.hpp"
