# SPDX-License-Identifier: GPL-3.0-or-later

# The fixture's three recordings in the order of the program's GGIR CSV (by result name).
calibrated_study <- local({
    cache <- NULL
    function() {
        if (is.null(cache)) {
            f <- fixture()
            out <- file.path(f$root, "out-ggir")
            cache <<- list(out = out,
                           df = calibrate(c(f$good1, f$good2, f$refused), out, jobs = 2))
        }
        cache
    }
})

bytes <- function(path) readBin(path, "raw", n = file.size(path))

test_that("ggir_backup writes the program's GGIR CSV for the accepted rows", {
    skip_without_cli()
    f <- fixture()
    study <- calibrated_study()
    accepted <- study$df[study$df$accepted %in% TRUE, ]
    expect_identical(nrow(accepted), 2L)
    path <- file.path(f$root, "backup-accepted.csv")
    expect_identical(ggir_backup(accepted, path), path)
    # The program's own file of the accepted rows (--ggir-csv-accepted-only), byte for byte.
    only <- file.path(f$root, "out-ggir-accepted")
    calibrate(c(f$good1, f$good2, f$refused), only, ggir_csv_accepted_only = TRUE)
    expect_identical(bytes(path), bytes(file.path(only, "accelcal-ggir-coefficients.csv")))
    # ... which are its full file's lines without the refused row.
    cli_lines <- readLines(file.path(study$out, "accelcal-ggir-coefficients.csv"),
                           encoding = "UTF-8")
    expect_identical(readLines(path, encoding = "UTF-8"),
                     cli_lines[!startsWith(cli_lines, "\"P03.csv\"")])
})

test_that("ggir_backup refuses rows that are not accepted, and writes nothing then", {
    skip_without_cli()
    f <- fixture()
    study <- calibrated_study()
    path <- file.path(f$root, "backup-refused.csv")
    expect_error(ggir_backup(study$df, path), "not accepted: P03.csv (refused)", fixed = TRUE)
    expect_false(file.exists(path))
})

test_that("with accepted_only = FALSE refused rows get the program's identity rows", {
    skip_without_cli()
    f <- fixture()
    study <- calibrated_study()
    path <- file.path(f$root, "backup-all.csv")
    ggir_backup(study$df, path, accepted_only = FALSE)
    expect_identical(bytes(path), bytes(file.path(study$out, "accelcal-ggir-coefficients.csv")))
    # The identity whatever the row says: GGIR must leave a refused recording as it is.
    altered <- study$df
    refused <- which(!altered$accepted)
    altered[refused, c("scale.x", "offset.x", "temperature.offset.z", "meantempcal")] <-
        list(1.5, 0.4, 0.01, 30)
    altered$use.temperature[refused] <- TRUE
    ggir_backup(altered, path, accepted_only = FALSE)
    expect_identical(bytes(path), bytes(file.path(study$out, "accelcal-ggir-coefficients.csv")))
    # A file that failed has no coefficients: no row, as in the program's file.
    broken <- file.path(f$root, "broken-ggir.csv")
    writeLines("no recording", broken)
    df <- calibrate(c(f$good1, broken), file.path(f$root, "out-ggir-broken"))
    expect_warning(ggir_backup(df, path, accepted_only = FALSE),
                   "no coefficients for broken-ggir.csv (failed)", fixed = TRUE)
    expect_identical(read.csv(path)$filename, "P01.csv")
    expect_error(ggir_backup(df, path), "broken-ggir.csv (failed)", fixed = TRUE)
})

test_that("ggir_backup replaces a file whole and leaves no temporary file", {
    skip_without_cli()
    f <- fixture()
    study <- calibrated_study()
    folder <- file.path(f$root, "atomic")
    dir.create(folder)
    path <- file.path(folder, "backup.csv")
    writeLines("an older file", path)
    ggir_backup(study$df[1L, ], path)
    expect_identical(list.files(folder, all.files = TRUE, no.. = TRUE), "backup.csv")
    back <- read.csv(path, check.names = FALSE)
    expect_identical(names(back), names(read_cli_ggir(study$out)))
    expect_identical(back$filename, "P01.csv")
    expect_equal(back$offset.x, study$df$offset.x[1L], tolerance = 1e-14)
    expect_error(ggir_backup(study$df[1L, ], file.path(folder, "no-such", "b.csv")),
                 "no folder")
    expect_error(ggir_backup(study$df[1L, ], folder), "is a folder")
    expect_identical(list.files(folder, all.files = TRUE, no.. = TRUE), "backup.csv")
    expect_error(ggir_backup(study$df[c("file", "accepted")], path), "lacks the columns")
})
