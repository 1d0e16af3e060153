# SPDX-License-Identifier: GPL-3.0-or-later

ggir_backup <- function(df, path, accepted_only = TRUE) {
    if (!is.data.frame(df)) stop("df must be the data frame calibrate() returns", call. = FALSE)
    if (!is.character(path) || length(path) != 1L || is.na(path) || !nzchar(path))
        stop("path must be one file's path", call. = FALSE)
    flag(accepted_only, "accepted_only")
    lacking <- setdiff(c("accepted", ggir_columns), names(df))
    if (length(lacking))
        stop("df lacks the columns ", paste(lacking, collapse = ", "),
             ": give the data frame calibrate() returns", call. = FALSE)
    name <- function(rows) {
        label <- df$filename[rows]
        if ("status" %in% names(df)) label <- paste0(label, " (", df$status[rows], ")")
        paste(label, collapse = ", ")
    }
    accepted <- df$accepted %in% TRUE
    # A row without coefficients: a file that failed, with no earlier result.
    has <- !is.na(df$scale.x)
    if (accepted_only && !all(accepted))
        stop("ggir_backup: not accepted: ", name(which(!accepted)),
             ". Give the accepted rows only (df[df$accepted %in% TRUE, ]), or ",
             "accepted_only = FALSE for the identity rows accelcal-cli writes for ",
             "refused calibrations", call. = FALSE)
    if (!all(has)) {
        warning("ggir_backup: no coefficients for ", name(which(!has)),
                ": left out (GGIR fits them itself)", call. = FALSE)
        df <- df[has, , drop = FALSE]
        accepted <- accepted[has]
    }
    rows <- df[ggir_columns]
    # GGIR picks a row by the file name alone.
    shared <- unique(rows$filename[duplicated(rows$filename)])
    if (length(shared))
        stop("ggir_backup: several rows are named ", paste(shared, collapse = ", "),
             ": GGIR picks a row by file name alone and would give one recording's ",
             "coefficients to another. Write them into separate files", call. = FALSE)
    unmatchable <- vapply(rows$filename, ggir_unmatchable, "", USE.NAMES = FALSE)
    if (any(nzchar(unmatchable)))
        stop("ggir_backup: GGIR cannot find the row of ",
             paste0(rows$filename, " (", unmatchable, ")")[nzchar(unmatchable)][1L],
             call. = FALSE)
    # A refused calibration gets the identity, without temperature terms, as accelcal-cli
    # writes it: GGIR then leaves the recording as it is.
    refused <- !accepted
    rows[refused, c("scale.x", "scale.y", "scale.z")] <- 1
    rows[refused, c("offset.x", "offset.y", "offset.z", "temperature.offset.x",
                    "temperature.offset.y", "temperature.offset.z", "meantempcal")] <- 0
    rows$use.temperature[refused] <- FALSE

    number <- function(x) {
        x <- as.double(x)
        ifelse(is.finite(x), sprintf("%.15g", x), "NA")
    }
    quoted <- function(x) {
        x[is.na(x)] <- ""
        paste0("\"", gsub("\"", "\"\"", enc2utf8(as.character(x)), fixed = TRUE), "\"")
    }
    # Quoted, as R writes names; a name with a quote in it bare, as GGIR's fread reads it.
    filename <- enc2utf8(as.character(rows$filename))
    filename <- ifelse(grepl("\"", filename, fixed = TRUE), filename, quoted(filename))
    fields <- list(filename)
    for (column in ggir_columns[2:13]) fields[[length(fields) + 1L]] <- number(rows[[column]])
    windows <- as.double(rows$n.10sec.windows)
    fields[[length(fields) + 1L]] <- ifelse(is.finite(windows), sprintf("%.0f", windows), "NA")
    fields[[length(fields) + 1L]] <- number(rows$n.hours.considered)
    fields[[length(fields) + 1L]] <- ifelse(is.na(rows$use.temperature), "NA",
                                            ifelse(rows$use.temperature, "TRUE", "FALSE"))
    fields[[length(fields) + 1L]] <- quoted(rows$QCmessage)
    fields[[length(fields) + 1L]] <- quoted(rows$device.serial.number)
    lines <- c(paste(ggir_columns, collapse = ","),
               if (nrow(rows)) do.call(paste, c(fields, sep = ",")))
    write_atomically(path, paste0(paste(lines, collapse = "\n"), "\n"))
    invisible(path)
}

# Why GGIR would not find a file's row by its name ("" when it would).
ggir_unmatchable <- function(name) {
    if (grepl("meta_", name, fixed = TRUE)) return("GGIR cuts a file name at 'meta_'")
    if (!grepl("\"", name, fixed = TRUE)) return("")
    if (startsWith(name, "\"") || grepl("[,\r\n]", name) || grepl("^[[:space:]]", name) ||
        grepl("[[:space:]]$", name))
        return(paste("GGIR's reader (fread) cannot read back a file name with a double quote",
                     "and a comma, a line break or a space at its ends"))
    ""
}

# The whole text, or nothing: written beside the file and renamed over it.
write_atomically <- function(path, text) {
    path <- path.expand(path)
    dir <- dirname(path)
    if (!dir.exists(dir)) stop("ggir_backup: no folder ", dir, call. = FALSE)
    if (dir.exists(path)) stop("ggir_backup: ", path, " is a folder", call. = FALSE)
    temporary <- tempfile(paste0(".", basename(path), "."), tmpdir = dir, fileext = ".partial")
    done <- FALSE
    on.exit(if (!done) unlink(temporary), add = TRUE)
    bytes <- charToRaw(enc2utf8(text))
    con <- file(temporary, "wb")
    written <- tryCatch({
        writeBin(bytes, con)
        TRUE
    }, error = function(e) e, finally = close(con))
    if (!isTRUE(written) || !identical(file.size(temporary), as.double(length(bytes))))
        stop("ggir_backup: cannot write ", temporary,
             if (inherits(written, "error")) paste0(": ", conditionMessage(written)),
             call. = FALSE)
    if (!file.rename(temporary, path))
        stop("ggir_backup: cannot rename ", temporary, " to ", path, call. = FALSE)
    done <- TRUE
}
