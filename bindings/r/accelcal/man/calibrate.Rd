% SPDX-License-Identifier: GPL-3.0-or-later
\name{calibrate}
\alias{calibrate}
\title{Calibrate Accelerometer Recordings with accelcal-cli}
\description{
  Runs \command{accelcal-cli calibrate} on the recordings and returns its results:
  one row per file given, in the order given, with the columns of the program's
  summary (\file{accelcal-summary.csv}) and the coefficients in the columns of GGIR's
  \code{backup.cal.coef} (\file{accelcal-ggir-coefficients.csv}).
}
\usage{
calibrate(files, outdir, ..., window_s = NULL, threshold_mg = NULL,
          method = NULL, temperature = TRUE, accept_mg = NULL,
          coefficients = NULL, corrected = FALSE, report = FALSE, force = FALSE,
          jobs = 1, cli = accelcal_cli())
}
\arguments{
  \item{files}{the paths of the recordings (\file{.cwa}, \file{.bin}, \file{.gt3x},
    \file{.csv}, \file{.csv.gz}): files, not folders or patterns (give
    \code{list.files(folder, full.names = TRUE)}).}
  \item{outdir}{the folder of the results (created when missing). A result there of
    the same file made with the same options is kept unless \code{force = TRUE}.}
  \item{...}{further options of \command{accelcal-cli calibrate}, by name:
    \code{name_of_option = value} gives \option{--name-of-option value}; \code{TRUE}
    gives the flag alone, \code{FALSE} or \code{NULL} nothing, several values repeat
    the option. For example \code{min_still = 20}, \code{guard = 2},
    \code{max_uncertainty_mg = 5}, \code{units = "g"}, \code{pool = c("a.csv", "b.csv")},
    \code{still_points = TRUE}, \code{ggir_csv_accepted_only = TRUE}. The program checks
    them; \command{accelcal-cli calibrate --help} lists them. The options
    \code{calibrate()} has arguments for, and those that choose the inputs or the
    tables' names (\option{--list}, \option{--recursive}, \option{--extensions},
    \option{--summary}, \option{--ggir-csv}), cannot be given here.}
  \item{window_s}{window length in seconds (\option{--window}); \code{NULL} for the
    program's default (10 s).}
  \item{threshold_mg}{the standard deviation, in mg, below which a window is still
    (\option{--threshold}); default 13 mg.}
  \item{method}{the fit: \code{"robust"} (the default), \code{"converged"} or
    \code{"ggir"} (\option{--method}).}
  \item{temperature}{\code{FALSE} fits no temperature terms
    (\option{--no-temperature}).}
  \item{accept_mg}{accept a calibration only when the error after it is below this,
    in mg (\option{--accept-mg}); default 10 mg.}
  \item{coefficients}{apply these coefficients instead of fitting
    (\option{--coefficients}): an accelcal JSON result, a GGIR CSV, or a folder of
    accelcal results.}
  \item{corrected}{also write each recording with the calibration applied
    (\option{--corrected}); its path is in the column \code{corrected}.}
  \item{report}{also write each recording's one-page report
    (\option{--report}; needs the report plugin of the package accelcal).}
  \item{force}{redo files whose results are up to date (\option{--force}).}
  \item{jobs}{how many files to calibrate at once (\option{--jobs}).}
  \item{cli}{the program; by default \code{\link{accelcal_cli}()}.}
}
\details{
  The program is run once for all the files, with \option{--quiet}. A file it could
  not process (unreadable, missing, not a recording) is a row with status
  \code{"failed"} and the program's message for it; so is a folder or a path that
  would be taken as a pattern, which are not given to the program. A file given
  twice (in any spelling) is calibrated once and has its row twice.

  Each row is checked to be of its file: the result it names holds the file's path.

  The program exits with status 2 when its command line is wrong (an unknown option,
  a value out of range): \code{calibrate()} then stops with the program's message.
  The program's warnings (for example that the GGIR CSV has no row for two
  recordings of one file name) are given as R warnings.
}
\value{
  A data frame with a row per element of \code{files}, in that order:
  \item{file}{the path as given.}
  \item{status}{\code{"calibrated"}, \code{"refused"}, \code{"skipped"} (an up-to-date
    result was kept; \code{accepted} says its verdict), \code{"failed"} or
    \code{"cancelled"}. A file that failed while an earlier result of it stands in
    \code{outdir} keeps that result's figures, as the program's summary does, and the
    message says so.}
  \item{accepted}{logical: whether the calibration is accepted; \code{NA} without a
    result.}
  \item{method, error_before_mg, error_after_mg, still_windows, considered_hours,
    calibration_uncertainty_mg, distinct_orientations, norm_mean_before_g,
    norm_mean_after_g, norm_sd_before_mg, norm_sd_after_mg, findings,
    coefficients_from, result, corrected, message}{the summary's columns, as the
    program rounds them; numbers as doubles (\code{still_windows} and
    \code{distinct_orientations} integers), \code{NA} when empty; \code{result} and
    \code{corrected} are paths relative to the working directory when \code{outdir}
    is.}
  \item{filename, scale.x, scale.y, scale.z, offset.x, offset.y, offset.z,
    temperature.offset.x, temperature.offset.y, temperature.offset.z, meantempcal,
    cal.error.start, cal.error.end, n.10sec.windows, n.hours.considered,
    use.temperature, QCmessage, device.serial.number}{the row the program writes for
    the file into its GGIR CSV, to full precision from its JSON result: the
    coefficients it applies (the identity for a refused calibration), errors in g,
    temperature terms only when used. The model is GGIR's:
    \code{(raw + offset) * scale + (T - meantempcal) * temperature.offset}.
    \code{NA} for a file without a result.}
  The attributes \code{cli_status} and \code{cli_stderr} hold the program's exit
  status and its lines on stderr.
}
\seealso{\code{\link{ggir_backup}} writes the GGIR columns as GGIR's
  \code{backup.cal.coef}.}
\examples{
\dontrun{
files <- list.files("recordings", pattern = "[.]cwa$", full.names = TRUE)
df <- calibrate(files, "calibration", jobs = 2)
df[, c("file", "status", "accepted", "error_after_mg")]
ggir_backup(df[df$accepted \%in\% TRUE, ], "calibration/backup.cal.coef.csv")
}
}
\keyword{file}
