// The fixed samples of tests/analysis/scipy_reference.py, shared by the tests that compare
// with SciPy's numbers for them.
#pragma once

#include <vector>

namespace battswarm::analysis::scipy_samples {

const std::vector<double> a3 = {2.1, 3.4, 1.9}, b4 = {4.0, 5.2, 4.4, 6.1};
const std::vector<double> a10 = {2.86, 2.79, 3.02, 2.71, 2.95, 2.88, 2.64, 3.10, 2.83, 2.91};
const std::vector<double> b10 = {2.92, 2.60, 2.75, 2.58, 2.81, 2.69, 2.77, 2.55, 2.73, 2.66};
const std::vector<double> a20 = {1.61, 1.58, 1.65, 1.60, 1.63, 1.57, 1.66, 1.59, 1.62, 1.64,
                                 1.60, 1.67, 1.56, 1.61, 1.63, 1.58, 1.65, 1.62, 1.59, 1.60};
const std::vector<double> b20 = {1.15, 1.13, 1.17, 1.14, 1.16, 1.12, 1.18, 1.15, 1.14, 1.16,
                                 1.13, 1.15, 1.17, 1.14, 1.16, 1.15, 1.12, 1.18, 1.14, 1.15};
const std::vector<double> t10 = {1.0, 2.0, 2.0, 3.0, 3.0, 3.0, 4.0, 5.0, 5.0, 6.0};
const std::vector<double> u10 = {2.0, 3.0, 3.0, 4.0, 5.0, 5.0, 5.0, 6.0, 7.0, 7.0};
const std::vector<double> c5 = {0.1, 0.4, 0.2, 0.9, 0.5};
const std::vector<double> d12 = {0.3, 0.8, 1.1, 0.7, 1.4, 0.95, 1.2, 0.6, 1.05, 1.3, 0.85, 1.5};
const std::vector<double> z10 = {2.92, 2.60, 2.80, 2.70, 2.90, 2.69, 2.85, 2.65, 2.80, 2.75};  // 2 zeros vs b10
const std::vector<double> v10 = {3.0, 2.5, 2.9, 2.4, 3.1, 2.8, 2.6, 2.7, 2.95, 2.45};
const std::vector<double> w10 = {2.5, 2.0, 2.9, 2.4, 3.1, 2.8, 2.6, 2.7, 2.95, 2.45};
const std::vector<double> p10 = {2.953, 2.581, 2.804, 2.636, 2.912, 2.641, 2.853, 2.561, 2.788, 2.727};
const std::vector<double> p20 = {1.1537, 1.1182, 1.1821, 1.1466, 1.1545, 1.1352, 1.1911, 1.1392, 1.1583, 1.1689,
                                 1.1217, 1.1576, 1.1654, 1.1518, 1.1749, 1.1463, 1.1398, 1.1704, 1.1296, 1.1623};
const std::vector<double> a3c = {0.3, 0.1, 0.5, 0.2, 0.35};
const std::vector<double> one3 = {1.0, 1.0, 1.0}, k3 = {1.0, 2.0, 3.0};

}  // namespace battswarm::analysis::scipy_samples
