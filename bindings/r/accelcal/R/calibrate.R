# SPDX-License-Identifier: GPL-3.0-or-later

# The columns of accelcal-cli's summary (DIR/accelcal-summary.csv), in its order.
summary_columns <- c("file", "status", "accepted", "method", "error_before_mg",
                     "error_after_mg", "still_windows", "considered_hours",
                     "calibration_uncertainty_mg", "distinct_orientations",
                     "norm_mean_before_g", "norm_mean_after_g", "norm_sd_before_mg",
                     "norm_sd_after_mg", "findings", "coefficients_from", "result",
                     "corrected", "message")
summary_integer <- c("still_windows", "distinct_orientations")
summary_double <- c("error_before_mg", "error_after_mg", "considered_hours",
                    "calibration_uncertainty_mg", "norm_mean_before_g", "norm_mean_after_g",
                    "norm_sd_before_mg", "norm_sd_after_mg")

# The columns of GGIR's backup.cal.coef, as accelcal-cli writes them
# (DIR/accelcal-ggir-coefficients.csv).
ggir_columns <- c("filename", "scale.x", "scale.y", "scale.z", "offset.x", "offset.y",
                  "offset.z", "temperature.offset.x", "temperature.offset.y",
                  "temperature.offset.z", "meantempcal", "cal.error.start", "cal.error.end",
                  "n.10sec.windows", "n.hours.considered", "use.temperature", "QCmessage",
                  "device.serial.number")

# Options calibrate() sets itself, or that would make a row of something other than one
# of the files given.
reserved_options <- c("out", "o", "jobs", "j", "quiet", "q", "help", "h", "list",
                      "recursive", "extensions", "summary", "ggir-csv", "window",
                      "threshold", "method", "no-temperature", "accept-mg", "coefficients",
                      "corrected", "report", "force", "f")

calibrate <- function(files, outdir, ..., window_s = NULL, threshold_mg = NULL,
                      method = NULL, temperature = TRUE, accept_mg = NULL,
                      coefficients = NULL, corrected = FALSE, report = FALSE, force = FALSE,
                      jobs = 1, cli = accelcal_cli()) {
    if (!is.character(files) || length(files) == 0L || anyNA(files))
        stop("files must be the paths of the recordings (a character vector without NA)",
             call. = FALSE)
    if (!is.character(outdir) || length(outdir) != 1L || is.na(outdir) || !nzchar(outdir))
        stop("outdir must be one folder's path", call. = FALSE)
    outdir <- path.expand(outdir)
    options <- c(
        number_option("--window", window_s, "window_s"),
        number_option("--threshold", threshold_mg, "threshold_mg"),
        text_option("--method", method, "method"),
        if (!flag(temperature, "temperature")) "--no-temperature",
        number_option("--accept-mg", accept_mg, "accept_mg"),
        text_option("--coefficients", coefficients, "coefficients", path = TRUE),
        if (flag(corrected, "corrected")) "--corrected",
        if (flag(report, "report")) "--report",
        if (flag(force, "force")) "--force",
        "--jobs", whole_number(jobs, "jobs"),
        further_options(list(...)))

    # Only files go to the program: a folder or a pattern would give rows of other files.
    expanded <- path.expand(files)
    keys <- vapply(expanded, canonical_path, "", USE.NAMES = FALSE)
    own_failure <- rep(NA_character_, length(files))
    is_folder <- dir.exists(expanded)
    own_failure[is_folder] <- paste0(files[is_folder],
                                     ": is a folder, not a recording (give its recordings' ",
                                     "paths, e.g. from list.files())")
    is_pattern <- !is_folder & !file.exists(expanded) & grepl("[*?[]", expanded)
    own_failure[is_pattern] <- paste0(files[is_pattern], ": no such file")
    inputs <- unique(expanded[is.na(own_failure)])

    run <- list(status = 0L, stdout = character(), stderr = character())
    summary <- NULL
    if (length(inputs) > 0L) {
        summary_path <- file.path(outdir, "accelcal-summary.csv")
        before <- file_state(summary_path)
        list_file <- NULL
        if (sum(nchar(inputs, "bytes") + 3L) > 100000L && listable(inputs)) {
            list_file <- tempfile("accelcal-inputs-", fileext = ".txt")
            on.exit(unlink(list_file), add = TRUE)
            writeLines(inputs, list_file, useBytes = TRUE)
            input_args <- c("--list", list_file)
        } else {
            input_args <- c("--", inputs)
        }
        run <- run_cli(cli, c("calibrate", "--out", outdir, "--quiet", options, input_args))
        if (run$status == 2L)
            stop(if (length(run$stderr)) paste(run$stderr, collapse = "\n")
                 else "accelcal-cli: the command line is wrong (exit status 2)", call. = FALSE)
        if (run$status == 127L && !length(run$stderr))
            stop("cannot run ", cli, call. = FALSE)
        if (!run$status %in% c(0L, 1L))
            stop("accelcal-cli stopped with exit status ", run$status,
                 if (length(run$stderr)) paste0(":\n", paste(run$stderr, collapse = "\n")),
                 call. = FALSE)
        for (w in grep("^accelcal-cli: warning: ", run$stderr, value = TRUE))
            warning(w, call. = FALSE)
        # A run that could not start (the folder locked or not writable, the report
        # plugin missing) leaves an earlier summary: none of its rows is this run's.
        after <- file_state(summary_path)
        if (!is.null(after) && (run$status == 0L || !identical(before, after)))
            summary <- read_summary(summary_path)
    }

    rows <- match_rows(summary, expanded, keys, own_failure)
    errors <- grep("^accelcal-cli: warning: ", run$stderr, value = TRUE, invert = TRUE)
    table <- if (is.null(summary)) empty_summary(0L) else summary
    out <- table[rows, , drop = FALSE]
    missing <- which(is.na(rows))
    if (length(missing)) {
        out[missing, ] <- empty_summary(length(missing))
        out$status[missing] <- "failed"
        out$message[missing] <- vapply(missing, function(i) {
            if (!is.na(own_failure[i])) return(own_failure[i])
            failure_message(expanded[i], errors)
        }, "")
    }
    out$file <- unname(files)

    # The coefficients, from each row's JSON result, which must be of that very file.
    ggir <- empty_ggir(length(files))
    ggir$filename <- file_name(expanded)
    parsed <- list()
    for (i in seq_along(files)) {
        result <- out$result[i]
        if (!nzchar(result)) next
        j <- parsed[[result]]
        if (is.null(j)) {
            j <- tryCatch(read_json_file(result), error = function(e) e)
            parsed[[result]] <- j
        }
        why <- if (inherits(j, "error")) {
            paste0("its result ", result, " cannot be read: ", conditionMessage(j))
        } else if (is.list(j$input) && nzchar(json_text(j$input$path)) &&
                   as_bytes(json_text(j$input$path)) != as_bytes(keys[i])) {
            paste0("the summary's row names the result ", result, " of another file, ",
                   json_text(j$input$path))
        } else {
            ""
        }
        if (nzchar(why)) {
            out[i, ] <- empty_summary(1L)
            out$file[i] <- unname(files[i])
            out$status[i] <- "failed"
            out$message[i] <- paste0(files[i], ": ", why)
            next
        }
        ggir[i, ] <- ggir_row(j, ggir$filename[i])
    }

    for (column in summary_integer) out[[column]] <- as.integer(as_number(out[[column]]))
    for (column in summary_double) out[[column]] <- as_number(out[[column]])
    out$accepted <- ifelse(out$accepted == "yes", TRUE, ifelse(out$accepted == "no", FALSE, NA))
    df <- cbind(out, ggir)
    rownames(df) <- NULL
    attr(df, "cli_status") <- run$status
    attr(df, "cli_stderr") <- run$stderr
    df
}

# --- the options ---------------------------------------------------------------------

flag <- function(x, name) {
    if (!is.logical(x) || length(x) != 1L || is.na(x))
        stop(name, " must be TRUE or FALSE", call. = FALSE)
    x
}

number_option <- function(option, x, name) {
    if (is.null(x)) return(NULL)
    if (!is.numeric(x) || length(x) != 1L || !is.finite(x))
        stop(name, " must be one number", call. = FALSE)
    c(option, as.character(x))
}

text_option <- function(option, x, name, path = FALSE) {
    if (is.null(x)) return(NULL)
    if (!is.character(x) || length(x) != 1L || is.na(x))
        stop(name, " must be one character string", call. = FALSE)
    c(option, if (path) path.expand(x) else x)
}

whole_number <- function(x, name) {
    if (!is.numeric(x) || length(x) != 1L || !is.finite(x) || x != round(x) || x < 1)
        stop(name, " must be a whole number from 1", call. = FALSE)
    as.character(as.integer(x))
}

# Named arguments of ...: name_with_underscores = value becomes --name-with-underscores
# value; TRUE a flag, FALSE or NULL nothing; several values repeat the option.
further_options <- function(extra) {
    if (!length(extra)) return(character())
    names <- names(extra)
    if (is.null(names) || any(!nzchar(names)))
        stop("the arguments in ... must be named: option_name = value, for --option-name ",
             "(a name that abbreviates an argument of calibrate(), as out for outdir, is ",
             "taken as that argument)", call. = FALSE)
    out <- character()
    for (k in seq_along(extra)) {
        name <- gsub("_", "-", names[k], fixed = TRUE)
        if (name %in% reserved_options)
            stop("--", name, " cannot be given in ...: ",
                 switch(name,
                        out = , o = "use outdir", jobs = , j = "use jobs",
                        window = "use window_s", threshold = "use threshold_mg",
                        "no-temperature" = "use temperature = FALSE",
                        "accept-mg" = "use accept_mg",
                        method = , coefficients = , corrected = , report = , force = ,
                        f = paste0("use the argument ", if (name == "f") "force" else name),
                        paste("calibrate() gives each recording by its path and reads",
                              "the tables by their default names")),
                 call. = FALSE)
        value <- extra[[k]]
        option <- paste0("--", name)
        if (is.null(value)) next
        if (is.logical(value)) {
            if (length(value) != 1L || is.na(value))
                stop(names[k], " must be TRUE or FALSE", call. = FALSE)
            if (value) out <- c(out, option)
        } else if (is.numeric(value) || is.character(value)) {
            if (!length(value) || anyNA(value) || (is.numeric(value) && !all(is.finite(value))))
                stop(names[k], " must be numbers or character strings without NA", call. = FALSE)
            text <- if (is.numeric(value)) as.character(value) else path.expand(value)
            for (v in text) out <- c(out, option, v)
        } else {
            stop(names[k], " must be TRUE/FALSE, numbers or character strings", call. = FALSE)
        }
    }
    out
}

# --- the inputs ----------------------------------------------------------------------

# The path as accelcal-cli keys a recording (std::filesystem::weakly_canonical of the
# absolute path): the existing part with its links resolved, then the rest.
canonical_path <- function(path) {
    if (.Platform$OS.type != "unix") return(normalizePath(path, "/", mustWork = FALSE))
    if (!startsWith(path, "/")) path <- file.path(getwd(), path)
    if (file.exists(path)) return(normalizePath(path, mustWork = TRUE))
    parts <- strsplit(path, "/", fixed = TRUE)[[1]]
    parts <- parts[nzchar(parts)]
    k <- length(parts)
    while (k > 0L && !file.exists(paste0("/", paste(parts[seq_len(k)], collapse = "/"))))
        k <- k - 1L
    head <- normalizePath(paste0("/", paste(parts[seq_len(k)], collapse = "/")),
                          mustWork = FALSE)
    rest <- character()
    for (p in parts[seq_along(parts) > k]) {
        if (p == ".") next
        if (p == ".." && length(rest)) rest <- rest[-length(rest)]
        else if (p != "..") rest <- c(rest, p)
    }
    if (!length(rest)) return(head)
    paste0(sub("/$", "", head), "/", paste(rest, collapse = "/"))
}

# Paths --list reads back as they are: one line each, nothing trimmed or taken as a comment.
listable <- function(paths) {
    !any(grepl("[\r\n]", paths) | grepl("^[[:space:]#]", paths) | grepl("[[:space:]]$", paths))
}

file_state <- function(path) {
    if (!file.exists(path)) return(NULL)
    list(mtime = unclass(file.mtime(path)), size = file.size(path),
         md5 = unname(md5sum(path)))
}

# --- the summary ---------------------------------------------------------------------

# Read as native strings: the paths in it are the bytes of file names, which R then hands
# back to the system as they are (marked UTF-8, they would be translated in a locale
# that is not, and name no file).
read_summary <- function(path) {
    table <- utils::read.csv(path, colClasses = "character", na.strings = character(),
                             check.names = FALSE, quote = "\"", comment.char = "",
                             stringsAsFactors = FALSE)
    lacking <- setdiff(summary_columns, names(table))
    if (length(lacking))
        stop(path, " lacks the columns ", paste(lacking, collapse = ", "),
             ": not a summary of this version of accelcal-cli", call. = FALSE)
    table[summary_columns]
}

empty_summary <- function(n) {
    table <- as.data.frame(matrix("", n, length(summary_columns)), stringsAsFactors = FALSE)
    names(table) <- summary_columns
    table
}

# For each file, the summary row of this very file: the row of this run (named as the
# file was given), the row of a spelling of the same file given before it, or a row
# of an earlier result of it (named by its canonical path); NA for none.
match_rows <- function(summary, given, keys, own_failure) {
    rows <- rep(NA_integer_, length(given))
    if (is.null(summary) || !nrow(summary)) return(rows)
    names <- as_bytes(summary$file)
    given <- as_bytes(given)
    keys <- as_bytes(keys)
    for (i in seq_along(given)) {
        if (!is.na(own_failure[i])) next
        rows[i] <- match(given[i], names)
        if (is.na(rows[i])) {
            earlier <- which(keys[seq_len(i - 1L)] == keys[i] & !is.na(rows[seq_len(i - 1L)]))
            rows[i] <- if (length(earlier)) rows[earlier[1L]] else match(keys[i], names)
        }
    }
    rows
}

# The last part of a path (std::filesystem::path::filename), cut as bytes: a UTF-8 name
# stays one in any locale, where basename() would translate it.
file_name <- function(path) {
    name <- sub("^.*/", "", path, useBytes = TRUE)
    Encoding(name) <- Encoding(path)
    name
}

# Paths compared as the bytes the program was given and wrote, whatever the locale
# (a UTF-8 name in the C locale is bytes R cannot translate).
as_bytes <- function(x) {
    x <- as.character(x)
    Encoding(x) <- "bytes"
    x
}

# The program's own words about a file it gave no row for.
failure_message <- function(path, errors) {
    prefix <- as_bytes(paste0("accelcal-cli: error: ", path, ": "))
    lines <- as_bytes(errors)
    n <- nchar(prefix, "bytes")
    mine <- errors[nchar(lines, "bytes") >= n & substr(lines, 1L, n) == prefix]
    if (length(mine)) return(sub("^accelcal-cli: error: ", "", mine[1L]))
    if (length(errors)) return(paste0(path, ": ", paste(errors, collapse = "; ")))
    paste0(path, ": accelcal-cli gave no result for it")
}

as_number <- function(x) {
    x[x == ""] <- NA
    suppressWarnings(as.numeric(x))
}

# --- the coefficients ----------------------------------------------------------------

empty_ggir <- function(n) {
    number <- rep(NA_real_, n)
    data.frame(filename = rep("", n),
               scale.x = number, scale.y = number, scale.z = number,
               offset.x = number, offset.y = number, offset.z = number,
               temperature.offset.x = number, temperature.offset.y = number,
               temperature.offset.z = number, meantempcal = number,
               cal.error.start = number, cal.error.end = number,
               n.10sec.windows = rep(NA_integer_, n), n.hours.considered = number,
               use.temperature = rep(NA, n), QCmessage = rep(NA_character_, n),
               device.serial.number = rep(NA_character_, n),
               stringsAsFactors = FALSE)
}

# The row accelcal-cli writes into its GGIR CSV for a result: the coefficients it applied
# (the identity for a refused calibration), temperature terms only when they are used.
ggir_row <- function(j, fallback_name) {
    applied <- if (is.list(j$applied)) j$applied else j
    scale <- json_triple(applied$scale)
    offset <- json_triple(applied$offset_g)
    slope <- json_triple(applied$temperature_coefficient_g_per_c)
    reference <- json_number(applied$reference_temperature_c)
    uses_temperature <- !is.na(reference) && any(is.na(slope) | slope != 0)
    if (!uses_temperature) {
        slope <- c(0, 0, 0)
        reference <- 0
    }
    recording <- json_text(j$file)
    qc <- Filter(function(s) is.character(s) && length(s) == 1L, j$qc)
    row <- empty_ggir(1L)
    row$filename <- if (nzchar(recording)) file_name(recording) else fallback_name
    row[c("scale.x", "scale.y", "scale.z")] <- as.list(scale)
    row[c("offset.x", "offset.y", "offset.z")] <- as.list(offset)
    row[c("temperature.offset.x", "temperature.offset.y", "temperature.offset.z")] <-
        as.list(slope)
    row$meantempcal <- reference
    row$cal.error.start <- json_number(j$error_before_mg) / 1000
    row$cal.error.end <- json_number(j$error_after_mg) / 1000
    row$n.10sec.windows <- as.integer(json_number(j$still_windows))
    row$n.hours.considered <- json_number(j$considered_hours)
    row$use.temperature <- uses_temperature
    row$QCmessage <- paste(unlist(qc), collapse = " ")
    row$device.serial.number <- json_text(j$serial)
    row
}
