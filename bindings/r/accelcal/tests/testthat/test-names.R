# SPDX-License-Identifier: GPL-3.0-or-later
# File names as the system has them (bytes, here UTF-8), in any locale R runs in.

test_that("names with a comma, quotes, a space, a leading dash and a non-ASCII letter", {
    skip_without_cli()
    f <- fixture()
    e_acute <- rawToChar(as.raw(c(0xc3, 0xa9)))  # é in UTF-8, unmarked: bytes as given
    folder <- file.path(f$root, "names")
    dir.create(folder)
    dash <- paste0("-dash n", e_acute, ".csv")
    odd <- paste0("odd, \"quoted\" n", e_acute, ".csv")
    refused <- paste0("refused ", e_acute, ".csv")
    old <- setwd(folder)
    on.exit(setwd(old))
    file.copy(f$good1, dash)
    file.copy(f$good2, odd)
    file.copy(f$refused, refused)
    expect_warning(df <- calibrate(c(dash, odd, refused), "out"),
                   "fread) cannot read back a file name", fixed = TRUE)
    expect_identical(df$file, c(dash, odd, refused))
    expect_identical(df$status, c("calibrated", "calibrated", "refused"))
    expect_identical(charToRaw(df$filename[2L]), charToRaw(odd))
    expect_identical(charToRaw(result_input(df$result[1L])),
                     charToRaw(file.path(normalizePath("."), dash)))
    # The program writes no GGIR row for a name fread cannot read back; ggir_backup
    # neither, and gives the others as the program does, byte for byte.
    expect_error(ggir_backup(df, "backup.csv", accepted_only = FALSE), "GGIR cannot find the row")
    ggir_backup(df[-2L, ], "backup.csv", accepted_only = FALSE)
    cli <- file.path("out", "accelcal-ggir-coefficients.csv")
    expect_identical(readBin("backup.csv", "raw", file.size("backup.csv")),
                     readBin(cli, "raw", file.size(cli)))
})
