% SPDX-License-Identifier: GPL-3.0-or-later
\name{accelcal_cli}
\alias{accelcal_cli}
\title{Find the accelcal-cli Program}
\description{
  The path of the \command{accelcal-cli} program the package runs.
}
\usage{
accelcal_cli()
}
\details{
  In this order: the option \code{accelcal.cli}, the environment variable
  \env{ACCELCAL_CLI}, or \command{accelcal-cli} on the \env{PATH} (where the Debian
  package accelcal installs it). An option or variable naming no executable file is an
  error, as is finding none.
}
\value{The program's path, a character string.}
\examples{
\dontrun{
options(accelcal.cli = "~/accelcal/build/app/cli/accelcal-cli")
accelcal_cli()
}
}
\keyword{utilities}
