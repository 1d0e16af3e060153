# SPDX-License-Identifier: GPL-3.0-or-later

with_settings <- function(option, env, path, code) {
    old_option <- options(accelcal.cli = option)
    old_env <- Sys.getenv(c("ACCELCAL_CLI", "PATH"), unset = NA)
    on.exit({
        options(old_option)
        for (name in names(old_env))
            if (is.na(old_env[[name]])) Sys.unsetenv(name)
            else do.call(Sys.setenv, setNames(list(old_env[[name]]), name))
    })
    if (is.na(env)) Sys.unsetenv("ACCELCAL_CLI") else Sys.setenv(ACCELCAL_CLI = env)
    Sys.setenv(PATH = path)
    force(code)
}

test_that("accelcal_cli takes the option, then ACCELCAL_CLI, then the PATH", {
    skip_without_cli()
    program <- cli_path()
    bin <- tempfile("accelcal-bin-")
    dir.create(bin)
    file.symlink(program, file.path(bin, "accelcal-cli"))
    missing <- file.path(bin, "no-such-program")
    with_settings(program, missing, "", expect_identical(accelcal_cli(), program))
    with_settings(NULL, program, "", expect_identical(accelcal_cli(), program))
    with_settings(NULL, NA, bin,
                  expect_identical(accelcal_cli(), file.path(bin, "accelcal-cli")))
    with_settings(missing, program, bin,
                  expect_error(accelcal_cli(), "options\\(accelcal.cli =\\) names .*not a file"))
    with_settings(NULL, missing, bin,
                  expect_error(accelcal_cli(), "ACCELCAL_CLI names .*not a file"))
    with_settings(NULL, NA, "", expect_error(accelcal_cli(), "accelcal-cli is not found"))
    with_settings(NULL, NA, "",
                  expect_error(calibrate("x.csv", tempfile()), "accelcal-cli is not found"))
})
