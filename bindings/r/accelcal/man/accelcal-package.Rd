% SPDX-License-Identifier: GPL-3.0-or-later
\name{accelcal-package}
\alias{accelcal-package}
\alias{accelcal}
\docType{package}
\title{Auto-Calibration of Accelerometer Recordings with accelcal}
\description{
  Functions over the \command{accelcal-cli} program: \code{\link{calibrate}} runs it on
  recordings and returns a data frame of its results, one row per file, and
  \code{\link{ggir_backup}} writes their coefficients as GGIR's \code{backup.cal.coef}.
  The program does the work (in parallel with \code{jobs}, keeping results that are up
  to date); the package reads the tables and JSON results it writes, whose meaning does
  not change between versions. \code{\link{accelcal_cli}} finds the program.
}
\references{
  van Hees V. T. et al. (2014). Autocalibration of accelerometer data for free-living
  physical activity assessment using local gravity and temperature: an evaluation on
  four continents. \emph{Journal of Applied Physiology} 117(7), 738--744.
  \doi{10.1152/japplphysiol.00421.2014}
}
\keyword{package}
