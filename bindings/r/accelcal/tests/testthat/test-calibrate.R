# SPDX-License-Identifier: GPL-3.0-or-later

test_that("calibrate gives one row per file, in the order given, failures included", {
    skip_without_cli()
    f <- fixture()
    broken <- file.path(f$root, "broken.csv")
    writeLines(c("this is", "no recording"), broken)
    missing <- file.path(f$root, "missing.csv")
    out <- file.path(f$root, "out-order")
    files <- c(f$refused, f$good2, broken, f$good1, missing)
    df <- calibrate(files, out, jobs = 2)

    expect_s3_class(df, "data.frame")
    expect_identical(nrow(df), length(files))
    expect_identical(df$file, files)
    expect_identical(df$filename, basename(files))
    expect_identical(df$status, c("refused", "calibrated", "failed", "calibrated", "failed"))
    expect_identical(df$accepted, c(FALSE, TRUE, NA, TRUE, NA))
    expect_identical(attr(df, "cli_status"), 1L)
    # Each row's result is that of its own file.
    for (i in c(1L, 2L, 4L)) {
        expect_true(file.exists(df$result[i]))
        expect_identical(result_input(df$result[i]), normalizePath(files[i]))
    }
    expect_identical(df$result[c(3L, 5L)], c("", ""))
    # A failed file's message is the program's own line about it on stderr.
    errors <- cli_stderr(c("calibrate", "--out", file.path(f$root, "out-direct"), "--quiet",
                           broken, missing))
    expect_identical(df$message[c(3L, 5L)], sub("^accelcal-cli: error: ", "", errors))
    expect_match(df$message[5L], "missing.csv: no such file", fixed = TRUE)
    # The columns: the summary's, then GGIR's; with their types.
    expect_identical(names(df)[1:19],
                     c("file", "status", "accepted", "method", "error_before_mg",
                       "error_after_mg", "still_windows", "considered_hours",
                       "calibration_uncertainty_mg", "distinct_orientations",
                       "norm_mean_before_g", "norm_mean_after_g", "norm_sd_before_mg",
                       "norm_sd_after_mg", "findings", "coefficients_from", "result",
                       "corrected", "message"))
    expect_identical(names(df)[20:37], names(read_cli_ggir(out)))
    expect_type(df$accepted, "logical")
    expect_type(df$still_windows, "integer")
    expect_type(df$n.10sec.windows, "integer")
    expect_type(df$error_before_mg, "double")
    expect_type(df$scale.x, "double")
    expect_type(df$use.temperature, "logical")
    expect_true(all(is.na(df[c(3L, 5L), c("error_before_mg", "scale.x", "offset.x")])))
    expect_true(all(df$error_after_mg[-c(3L, 5L)] < 1))
    expect_true(all(df$still_windows[-c(3L, 5L)] > 1000L))
    expect_identical(df$findings[1L], "refused offset_implausible")
})

test_that("the coefficients are the program's, to the last digit it writes", {
    skip_without_cli()
    f <- fixture()
    out <- file.path(f$root, "out-numbers")
    files <- c(f$good2, f$refused, f$good1)
    df <- calibrate(files, out, jobs = 2)
    ggir <- read_cli_ggir(out)
    expect_setequal(ggir$filename, df$filename)
    numbers <- c(axes("scale"), axes("offset"), axes("temperature.offset"), "meantempcal",
                 "cal.error.start", "cal.error.end", "n.hours.considered")
    for (i in seq_len(nrow(df))) {
        row <- ggir[ggir$filename == df$filename[i], ]
        for (column in numbers) {
            expect_identical(sprintf("%.15g", df[[column]][i]), row[[column]], label = column)
            expect_equal(df[[column]][i], as.numeric(row[[column]]), tolerance = 1e-14)
        }
        expect_identical(as.character(df$n.10sec.windows[i]), row$n.10sec.windows)
        expect_identical(df$still_windows[i], df$n.10sec.windows[i])
        expect_identical(toupper(as.character(df$use.temperature[i])), row$use.temperature)
        expect_identical(df$QCmessage[i], row$QCmessage)
        expect_identical(df$device.serial.number[i], row$device.serial.number)
        # ... and those of the JSON result, which the GGIR CSV rounds to 15 digits.
        applied <- result_applied(df$result[i])
        expect_equal(unlist(df[i, axes("offset")], use.names = FALSE), applied$offset,
                     tolerance = 1e-15)
        expect_equal(unlist(df[i, axes("scale")], use.names = FALSE), applied$scale,
                     tolerance = 1e-15)
    }
    # A refused calibration's coefficients are the identity, as the program applies them.
    refused <- df[df$status == "refused", ]
    expect_identical(unlist(refused[axes("scale")], use.names = FALSE), c(1, 1, 1))
    expect_identical(unlist(refused[axes("offset")], use.names = FALSE), c(0, 0, 0))
    expect_false(refused$use.temperature)
    # The summary's figures, rounded as it writes them.
    summary <- utils::read.csv(file.path(out, "accelcal-summary.csv"), colClasses = "character")
    for (i in seq_len(nrow(df))) {
        row <- summary[summary$file == files[i], ]
        expect_identical(sprintf("%.3f", df$error_before_mg[i]), row$error_before_mg)
        expect_identical(df$status[i], row$status)
    }
})

test_that("the coefficients are close to the simulation's truth", {
    skip_without_cli()
    f <- fixture()
    df <- calibrate(c(f$good1, f$good2), file.path(f$root, "out-truth"), jobs = 2)
    expect_identical(df$accepted, c(TRUE, TRUE))
    for (i in 1:2) {
        truth <- read_truth(df$file[i])
        scale <- unlist(df[i, axes("scale")], use.names = FALSE)
        offset <- unlist(df[i, axes("offset")], use.names = FALSE)
        slope <- unlist(df[i, axes("temperature.offset")], use.names = FALSE)
        # The truth's offsets are at its reference temperature; the fit's at meantempcal.
        truth_offset <- truth$offset +
            (df$meantempcal[i] - truth$reference) * truth$slope / truth$scale
        expect_true(df$use.temperature[i])
        expect_lt(max(abs(scale - truth$scale)), 5e-4)
        expect_lt(max(abs(offset - truth_offset)), 1e-3)     # 1 mg
        expect_lt(max(abs(slope - truth$slope)), 1e-4)       # g per °C
    }
})

test_that("a name that is a pattern, or a folder, never gives a row of other files", {
    skip_without_cli()
    f <- fixture()
    folder <- file.path(f$root, "patterns")
    dir.create(folder)
    file.copy(f$good1, file.path(folder, "x1.csv"))
    out <- file.path(f$root, "out-patterns")
    files <- c(file.path(folder, "x[1].csv"), folder, f$good2, file.path(folder, "*.csv"))
    df <- calibrate(files, out)
    expect_identical(df$file, files)
    expect_identical(df$status, c("failed", "failed", "calibrated", "failed"))
    expect_identical(df$message[1L], paste0(files[1L], ": no such file"))
    expect_match(df$message[2L], "is a folder", fixed = TRUE)
    expect_identical(result_input(df$result[3L]), normalizePath(f$good2))
    expect_length(list.files(out, pattern = "^x1\\.csv"), 0L)
})

test_that("relative paths find their rows among the results of earlier runs", {
    skip_without_cli()
    f <- fixture()
    old <- setwd(f$root)
    on.exit(setwd(old))
    out <- "out-relative"
    # Earlier results of both files, by their absolute paths: rows the summary keeps.
    calibrate(c(f$good1, f$good2), out)
    files <- c("siteA", "siteA/P02.csv", "siteA/./P01.csv", "siteA/P01.csv")
    df <- calibrate(files, out)
    expect_identical(df$file, files)
    expect_identical(df$status, c("failed", "skipped", "skipped", "skipped"))
    expect_identical(result_input(df$result[2L]), normalizePath(f$good2))
    expect_identical(result_input(df$result[3L]), normalizePath(f$good1))
    expect_identical(df$result[4L], df$result[3L])
    expect_true(startsWith(df$result[2L], "out-relative/"))
    expect_identical(df$offset.x[2:4], calibrate(c(f$good2, f$good1, f$good1), out)$offset.x)
})

test_that("recordings of one name in two folders, and one file named twice, keep their rows", {
    skip_without_cli()
    f <- fixture()
    other <- simulate_recording(file.path(f$root, "siteB", "P01.csv"), 4)
    again <- file.path(dirname(f$good1), ".", "P01.csv")
    out <- file.path(f$root, "out-names")
    expect_warning(df <- calibrate(c(other, f$good1, again), out, jobs = 2),
                   "several recordings have that file name")
    expect_identical(df$status, c("calibrated", "calibrated", "calibrated"))
    expect_identical(df$filename, rep("P01.csv", 3L))
    expect_identical(result_input(df$result[1L]), normalizePath(other))
    expect_identical(result_input(df$result[2L]), normalizePath(f$good1))
    expect_identical(df$result[3L], df$result[2L])
    expect_false(isTRUE(all.equal(df$offset.x[1L], df$offset.x[2L])))
    for (i in 1:2)
        expect_equal(unlist(df[i, axes("offset")], use.names = FALSE),
                     result_applied(df$result[i])$offset, tolerance = 1e-15)
    # GGIR would not know whose row is whose: the program writes none, nor does ggir_backup.
    expect_false("P01.csv" %in% read_cli_ggir(out)$filename)
    expect_error(ggir_backup(df[1:2, ], file.path(out, "backup.csv")), "several rows are named")
})

test_that("a second run keeps results that are up to date, and force redoes them", {
    skip_without_cli()
    f <- fixture()
    out <- file.path(f$root, "out-again")
    first <- calibrate(c(f$good1, f$refused), out)
    second <- calibrate(c(f$good1, f$refused), out)
    expect_identical(second$status, c("skipped", "skipped"))
    expect_identical(second$accepted, first$accepted)
    expect_identical(second[axes("offset")], first[axes("offset")])
    third <- calibrate(c(f$refused, f$good1), out, force = TRUE)
    expect_identical(third$status, c("refused", "calibrated"))
    expect_identical(third$offset.x, first$offset.x[2:1])
})

test_that("a file that fails after an earlier result keeps the program's word for it", {
    skip_without_cli()
    f <- fixture()
    copy <- file.path(f$root, "changing", "P09.csv")
    dir.create(dirname(copy))
    file.copy(f$good2, copy)
    out <- file.path(f$root, "out-changing")
    expect_identical(calibrate(copy, out)$status, "calibrated")
    writeLines("no longer a recording", copy)
    df <- calibrate(copy, out)
    errors <- cli_stderr(c("calibrate", "--out", file.path(f$root, "out-changing-direct"),
                           "--quiet", copy))
    expect_identical(df$status, "failed")
    expect_true(startsWith(df$message, sub("^accelcal-cli: error: ", "", errors)))
    expect_match(df$message, "the earlier result stands", fixed = TRUE)
})

test_that("options reach the program", {
    skip_without_cli()
    f <- fixture()
    out <- file.path(f$root, "out-options")
    df <- calibrate(f$good1, out, temperature = FALSE, window_s = 20, method = "converged")
    text <- read_text(df$result)
    expect_identical(json_number_of(text, "window_s"), 20)
    expect_identical(json_string_of(text, "method"), "converged")
    expect_identical(df$method, "converged")
    expect_false(df$use.temperature)
    expect_identical(unlist(df[axes("temperature.offset")], use.names = FALSE), c(0, 0, 0))
    expect_identical(calibrate(f$good1, out, accept_mg = 0.1)$status, "refused")
    # Further options by name through ...: min_still = N is --min-still N.
    expect_identical(calibrate(f$good1, out, min_still = 100000)$accepted, FALSE)
    expect_identical(calibrate(f$good1, out, min_still = 10)$accepted, TRUE)
})

test_that("more files than a command line holds go to the program in a list", {
    skip_without_cli()
    f <- fixture()
    folder <- file.path(f$root, "many", strrep("a-long-folder-name-", 4L))
    missing <- file.path(folder, sprintf("missing-%04d.csv", 1:1500))
    expect_gt(sum(nchar(missing)), 150000)
    files <- c(missing[1:750], f$good1, missing[751:1500])
    df <- calibrate(files, file.path(f$root, "out-many"))
    expect_identical(df$file, files)
    expect_identical(df$status[751L], "calibrated")
    expect_identical(result_input(df$result[751L]), normalizePath(f$good1))
    expect_identical(df$message[-751L], paste0(files[-751L], ": no such file"))
})

test_that("a wrong command line stops with the program's message", {
    skip_without_cli()
    f <- fixture()
    out <- file.path(f$root, "out-wrong")
    message <- paste(cli_stderr(c("calibrate", "--out", out, "--quiet", "--threshold", "1000",
                                  f$good1)), collapse = "\n")
    expect_match(message, "--threshold 1000", fixed = TRUE)
    error <- tryCatch(calibrate(f$good1, out, threshold_mg = 1000), error = identity)
    expect_s3_class(error, "error")
    expect_identical(conditionMessage(error), message)
    expect_error(calibrate(f$good1, out, method = "nope"), "unknown fit method 'nope'",
                 fixed = TRUE)
    expect_error(calibrate(f$good1, out, bogus_option = 1), "unknown option --bogus-option",
                 fixed = TRUE)
    expect_false(dir.exists(out))
    # What calibrate() checks itself.
    expect_error(calibrate(f$good1, out, jobs = 0), "jobs must be")
    expect_error(calibrate(f$good1, outdir = out, out = "elsewhere"), "use outdir")
    expect_error(calibrate(f$good1, out, 3), "must be named")
    expect_error(calibrate(character(), out), "files must be")
    expect_error(calibrate(f$good1, out, temperature = NA), "temperature must be TRUE or FALSE")
})
