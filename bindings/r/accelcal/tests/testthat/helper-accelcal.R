# SPDX-License-Identifier: GPL-3.0-or-later
# The program the tests run (ACCELCAL_CLI, or accelcal-cli on the PATH), simulated
# recordings with a known truth, and readers of the program's own files that share no
# code with the package.

cli_path <- function() tryCatch(accelcal_cli(), error = function(e) "")

# Skipped without the program; a failure when ACCELCAL_CLI names one that is not there.
skip_without_cli <- function() {
    if (nzchar(cli_path())) return(invisible())
    if (nzchar(Sys.getenv("ACCELCAL_CLI"))) accelcal_cli()
    skip("accelcal-cli is not found (set ACCELCAL_CLI)")
}

# The program's stderr lines for a command line.
cli_stderr <- function(args) {
    as.character(suppressWarnings(system2(cli_path(), shQuote(args), stdout = FALSE,
                                          stderr = TRUE)))
}

simulate_recording <- function(path, seed, offset = NULL) {
    dir.create(dirname(path), recursive = TRUE, showWarnings = FALSE)
    args <- c("simulate", "--days", "1", "--rate", "10", "--seed", seed, "--quiet",
              if (!is.null(offset)) c("--offset", offset), path)
    status <- system2(cli_path(), shQuote(args))
    if (status != 0) stop("accelcal-cli simulate failed for ", path)
    path
}

# Three recordings of one day, made once: two the program accepts and one with an
# implausible offset, which it refuses.
fixture <- local({
    cache <- NULL
    function() {
        if (is.null(cache)) {
            root <- tempfile("accelcal-test-")
            dir.create(root)
            site <- file.path(root, "siteA")
            cache <<- list(root = root,
                           good1 = simulate_recording(file.path(site, "P01.csv"), 1),
                           good2 = simulate_recording(file.path(site, "P02.csv"), 2),
                           refused = simulate_recording(file.path(site, "P03.csv"), 3,
                                                        "0.45,0.01,-0.02"))
        }
        cache
    }
})

read_text <- function(path) paste(readLines(path, warn = FALSE, encoding = "UTF-8"), collapse = "\n")

# A JSON array of three numbers, or a number, by its key's first appearance.
json_triple_of <- function(text, key) {
    m <- regmatches(text, regexec(paste0("\"", key, "\": *\\[([^]]*)\\]"), text))[[1]]
    as.numeric(strsplit(m[2], ",", fixed = TRUE)[[1]])
}
json_number_of <- function(text, key) {
    m <- regmatches(text, regexec(paste0("\"", key, "\": *([-+0-9.eE]+)"), text))[[1]]
    as.numeric(m[2])
}
json_string_of <- function(text, key) {
    regmatches(text, regexec(paste0("\"", key, "\": *\"([^\"]*)\""), text))[[1]][2]
}

# The simulation's truth (OUT.truth.json beside OUT.csv).
read_truth <- function(recording) {
    text <- read_text(sub("\\.csv$", ".truth.json", recording))
    list(offset = json_triple_of(text, "offset_g"), scale = json_triple_of(text, "scale"),
         slope = json_triple_of(text, "temperature_coefficient_g_per_c"),
         reference = json_number_of(text, "reference_temperature_c"))
}

# The input path a result names ("input": {"path": ...}).
result_input <- function(result) {
    text <- read_text(result)
    regmatches(text, regexec("\"input\": *\\{[^}]*\"path\": *\"([^\"]*)\"", text))[[1]][2]
}

# The applied coefficients of a result ("applied": {...}).
result_applied <- function(result) {
    text <- read_text(result)
    block <- regmatches(text, regexec("\"applied\": *\\{[^}]*\\}", text))[[1]][1]
    list(offset = json_triple_of(block, "offset_g"), scale = json_triple_of(block, "scale"),
         slope = json_triple_of(block, "temperature_coefficient_g_per_c"))
}

# The program's GGIR CSV, read as text fields: the exact digits it wrote.
read_cli_ggir <- function(outdir) {
    utils::read.csv(file.path(outdir, "accelcal-ggir-coefficients.csv"),
                    colClasses = "character", check.names = FALSE, na.strings = character(),
                    encoding = "UTF-8")
}

axes <- function(prefix) paste0(prefix, c(".x", ".y", ".z"))
