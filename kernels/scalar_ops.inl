// Scalar meanings of the kernel primitives, matching the vector instructions bit for bit
// (maxpd/minpd return the second operand when either is NaN or both are zero).
// Included inside an ISA-named namespace, like the kernels.
inline double vmax(double a, double b) { return a > b ? a : b; }
inline double vmin(double a, double b) { return a < b ? a : b; }
inline double vselect(bool m, double a, double b) { return m ? a : b; }
inline double vsqrt(double a) { return std::sqrt(a); }
