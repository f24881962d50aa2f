#include "core/detail/eigen_instances.hpp"

template class Eigen::JacobiSVD<Eigen::MatrixXd>;
