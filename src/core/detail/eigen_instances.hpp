// Eigen decompositions of dynamic double matrices, instantiated once (src/core/eigen_instances.cpp)
// instead of in every translation unit that uses them: JacobiSVD<MatrixXd> alone costs ~7 s of
// compile at -O3 in each unity batch that instantiates it. Include this instead of <Eigen/SVD>.
#pragma once

#include <Eigen/Dense>
#include <Eigen/SVD>

extern template class Eigen::JacobiSVD<Eigen::MatrixXd>;
