% SPDX-License-Identifier: GPL-3.0-or-later
\name{ggir_backup}
\alias{ggir_backup}
\title{Write Coefficients as GGIR's backup.cal.coef}
\description{
  Writes the coefficients of \code{\link{calibrate}}'s rows into the CSV file GGIR
  reads with its argument \code{backup.cal.coef}: the columns, their order and the
  numbers' digits of the program's own \file{accelcal-ggir-coefficients.csv}.
}
\usage{
ggir_backup(df, path, accepted_only = TRUE)
}
\arguments{
  \item{df}{a data frame \code{\link{calibrate}} returned, or rows of it.}
  \item{path}{the file to write. It is written beside its place and renamed there, so
    that a reader never sees half of it.}
  \item{accepted_only}{\code{TRUE} (the default) stops when a row is not an accepted
    calibration. \code{FALSE} writes a refused calibration as the identity (scales 1,
    offsets 0, no temperature terms), as the program does, so that GGIR leaves the
    recording as it is; rows without coefficients (files that failed) are then left out
    with a warning, and GGIR fits those recordings itself.}
}
\details{
  GGIR picks a recording's row by its file name alone: rows that share a file name
  (\file{siteA/P01.cwa} and \file{siteB/P01.cwa}) stop \code{ggir_backup}; write them
  into separate files. So does a name GGIR cannot match (one containing
  \code{meta_}). Rows are written in the order of \code{df}.
}
\value{\code{path}, invisibly.}
\seealso{\code{\link{calibrate}}.}
\examples{
\dontrun{
df <- calibrate(files, "calibration")
ggir_backup(df[df$accepted \%in\% TRUE, ], "backup.cal.coef.csv")
# GGIR::GGIR(datadir = "recordings", outputdir = "ggir",
#            backup.cal.coef = "backup.cal.coef.csv")
}
}
\keyword{file}
