#include "calib/significance.hpp"

#include <gsl/gsl_cdf.h>

namespace tsesim::calib {

double significance_threshold(double dof) { return dof > 0.0 ? gsl_cdf_tdist_Pinv(0.975, dof) : 2.0; }

}  // namespace tsesim::calib
