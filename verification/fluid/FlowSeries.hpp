#pragma once
// Analytic references for the liquid, summed to convergence.
// Start-up plane Couette (lid at z = h set moving at t = 0):
//   u = U [z/h + (2/pi) sum_n ((-1)^n / n) sin(n pi z/h) exp(-n^2 pi^2 nu t / h^2)].
// Lid-driven duct, walls at y = 0, W and z = 0, lid at z = H (steady Stokes, periodic x):
//   u = sum_{n odd} (4U/(n pi)) sin(n pi y/W) sinh(n pi z/W) / sinh(n pi H/W),
// with the sinh ratio evaluated as exp(n pi (z-H)/W) (1 - e^{-2 n pi z/W}) / (1 - e^{-2 n pi H/W}),
// its flow rate Q = sum (8 U W^2/(n pi)^3) tanh(n pi H/(2W)) and the x-force on the bottom wall
// per unit length F/L = (8 mu U/pi) sum 1/(n sinh(n pi H/W)).
namespace bedshear::verify {

double couette_startup(double z, double t, double U, double h, double nu);
double duct_velocity(double y, double z, double U, double W, double H);
double duct_flow_rate(double U, double W, double H);
double duct_bottom_force(double U, double W, double H, double mu, double L);

}  // namespace bedshear::verify
