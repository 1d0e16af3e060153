# SPDX-License-Identifier: GPL-3.0-or-later
# What calibrate() does when the program's tables are not of this run or not of the file:
# stand-in programs that write such tables.

stand_in <- function(lines) {
    path <- tempfile("accelcal-stand-in-")
    writeLines(c("#!/bin/sh", lines), path)
    Sys.chmod(path, "0755")
    path
}

test_that("a summary row naming the result of another file is not taken", {
    skip_on_os("windows")
    skip_without_cli()
    f <- fixture()
    out <- file.path(f$root, "out-other")
    real <- calibrate(f$good2, out)
    # A program that gives the file P01.csv the row and the result of P02.csv.
    fake <- stand_in(c(
        sprintf("printf '%%s\\n' '%s' > '%s/accelcal-summary.csv'",
                paste(names(real)[1:19], collapse = ","), out),
        sprintf("printf '%%s\\n' '%s,calibrated,yes,robust,,,,,,,,,,,calibrated,,%s,,fine' >> '%s/accelcal-summary.csv'",
                f$good1, real$result, out),
        "exit 0"))
    df <- calibrate(f$good1, out, cli = fake)
    expect_identical(df$status, "failed")
    expect_match(df$message, paste0("of another file, ", normalizePath(f$good2)), fixed = TRUE)
    expect_true(is.na(df$scale.x))
    expect_identical(df$result, "")
})

test_that("a run that could not start is not given the rows of an earlier run", {
    skip_on_os("windows")
    skip_without_cli()
    f <- fixture()
    out <- file.path(f$root, "out-stale")
    expect_identical(calibrate(f$good1, out)$status, "calibrated")
    # A program that fails before it rewrites the summary, as when --out is not writable.
    fake <- stand_in(c(
        sprintf("echo 'accelcal-cli: error: %s: cannot take the folder' >&2", out),
        "exit 1"))
    df <- calibrate(f$good1, out, cli = fake)
    expect_identical(df$status, "failed")
    expect_identical(df$accepted, NA)
    expect_match(df$message, "cannot take the folder", fixed = TRUE)
    expect_identical(attr(df, "cli_status"), 1L)
    # The program's line about the file, when it has one.
    fake <- stand_in(c(sprintf("echo 'accelcal-cli: error: %s: cannot read it' >&2", f$good1),
                       "exit 1"))
    df <- calibrate(f$good1, out, cli = fake)
    expect_identical(df$message, paste0(f$good1, ": cannot read it"))
    # An exit status other than 0, 1 or 2 stops, with the program's words.
    killed <- stand_in(c("echo 'accelcal-cli: stopped' >&2", "exit 143"))
    expect_error(calibrate(f$good1, out, cli = killed), "exit status 143:\naccelcal-cli: stopped",
                 fixed = TRUE)
})
