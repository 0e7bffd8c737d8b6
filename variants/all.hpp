#pragma once
// One line per production variant: adding a variant is its header plus one line here.
#include "variants/approx_dp.hpp"
#include "variants/cross_product.hpp"
#include "variants/exact_dp.hpp"
#include "variants/unitized_endpoints.hpp"
