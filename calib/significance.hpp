#pragma once
// How many standard errors an estimate must exceed to count at 95 %: Student's two-sided quantile for the degrees
// of freedom of its error (4.30 for 2, 2.23 for 10), or two when they are unknown (an error from a source that did
// not keep them). A few period means give a standard error that is itself uncertain, hence Student, not normal.
namespace tsesim::calib {

double significance_threshold(double dof);

}  // namespace tsesim::calib
