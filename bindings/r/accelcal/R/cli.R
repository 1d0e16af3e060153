# SPDX-License-Identifier: GPL-3.0-or-later

accelcal_cli <- function() {
    chosen <- function(path, where) {
        path <- path.expand(path)
        if (!file.exists(path) || dir.exists(path))
            stop(where, " names ", path, ", which is not a file", call. = FALSE)
        if (file.access(path, 1L) != 0L)
            stop(where, " names ", path, ", which is not executable", call. = FALSE)
        normalizePath(path)
    }
    option <- getOption("accelcal.cli")
    if (!is.null(option)) {
        if (!is.character(option) || length(option) != 1L || is.na(option) || !nzchar(option))
            stop("options(accelcal.cli =) must be the path of accelcal-cli", call. = FALSE)
        return(chosen(option, "options(accelcal.cli =)"))
    }
    env <- Sys.getenv("ACCELCAL_CLI")
    if (nzchar(env)) return(chosen(env, "the environment variable ACCELCAL_CLI"))
    found <- Sys.which("accelcal-cli")
    if (nzchar(found)) return(unname(found))
    stop("accelcal-cli is not found: install the Debian package accelcal-cli (it puts ",
         "accelcal-cli on the PATH), or name the program with ",
         "options(accelcal.cli = \"/path/to/accelcal-cli\") or the environment variable ",
         "ACCELCAL_CLI", call. = FALSE)
}

# Runs the program; the exit status, stdout and stderr lines.
run_cli <- function(cli, args) {
    out <- tempfile("accelcal-stdout-")
    err <- tempfile("accelcal-stderr-")
    on.exit(unlink(c(out, err)), add = TRUE)
    status <- suppressWarnings(system2(cli, shQuote(args), stdout = out, stderr = err))
    read <- function(path) {
        if (!file.exists(path)) return(character())
        lines <- readLines(path, warn = FALSE, encoding = "UTF-8")
        lines
    }
    list(status = as.integer(status), stdout = read(out), stderr = read(err))
}
