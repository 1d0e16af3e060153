# SPDX-License-Identifier: GPL-3.0-or-later
# A small JSON reader for accelcal's result files (base R only): objects become named
# lists, arrays lists, null NULL, numbers doubles.

read_json_file <- function(path) {
    size <- file.size(path)
    if (is.na(size)) stop("cannot read ", path, call. = FALSE)
    text <- rawToChar(readBin(path, "raw", n = size))
    Encoding(text) <- "UTF-8"
    parse_json(text, path)
}

parse_json <- function(text, what = "the text") {
    pattern <- paste0('"(?:[^"\\\\]|\\\\.)*"',
                      "|-?(?:0|[1-9][0-9]*)(?:\\.[0-9]+)?(?:[eE][-+]?[0-9]+)?",
                      "|true|false|null|[][{}:,]|\\S")
    tokens <- regmatches(text, gregexpr(pattern, text, perl = TRUE))[[1]]
    pos <- 1L
    bad <- function(why) stop(what, ": not valid JSON: ", why, call. = FALSE)
    take <- function() {
        if (pos > length(tokens)) bad("it ends too early")
        tok <- tokens[pos]
        pos <<- pos + 1L
        tok
    }
    value <- function() {
        tok <- take()
        first <- substr(tok, 1L, 1L)
        if (tok == "{") return(members("}", TRUE))
        if (tok == "[") return(members("]", FALSE))
        if (first == '"') return(json_string(tok))
        if (tok == "true") return(TRUE)
        if (tok == "false") return(FALSE)
        if (tok == "null") return(NULL)
        if (grepl("^-?[0-9]", tok)) return(as.numeric(tok))
        bad(paste0("unexpected '", tok, "'"))
    }
    members <- function(close, named) {
        out <- list()
        keys <- character()
        if (pos <= length(tokens) && tokens[pos] == close) {
            pos <<- pos + 1L
            if (named) names(out) <- character()
            return(out)
        }
        repeat {
            if (named) {
                key <- take()
                if (substr(key, 1L, 1L) != '"') bad(paste0("a key expected, not '", key, "'"))
                keys <- c(keys, json_string(key))
                if (take() != ":") bad("':' expected")
            }
            out[length(out) + 1L] <- list(value())
            sep <- take()
            if (sep == close) break
            if (sep != ",") bad(paste0("',' or '", close, "' expected, not '", sep, "'"))
        }
        if (named) names(out) <- keys
        out
    }
    result <- value()
    if (pos <= length(tokens)) bad(paste0("'", tokens[pos], "' after the end"))
    result
}

json_string <- function(tok) {
    s <- substr(tok, 2L, nchar(tok) - 1L)
    if (!grepl("\\", s, fixed = TRUE)) return(s)
    m <- gregexpr("\\\\(u[dD][89abAB][0-9a-fA-F]{2}\\\\u[dD][c-fC-F][0-9a-fA-F]{2}|u[0-9a-fA-F]{4}|.)",
                  s, perl = TRUE)
    escapes <- regmatches(s, m)[[1]]
    simple <- c('"' = '"', "\\" = "\\", "/" = "/", b = "\b", f = "\f", n = "\n", r = "\r",
                t = "\t")
    decoded <- vapply(escapes, function(e) {
        body <- substr(e, 2L, nchar(e))
        if (nchar(body) == 1L) {
            if (!body %in% names(simple)) stop("not valid JSON: the escape \\", body, call. = FALSE)
            return(simple[[body]])
        }
        codes <- strtoi(regmatches(body, gregexpr("[0-9a-fA-F]{4}", body))[[1]], 16L)
        if (length(codes) == 2L)
            codes <- 0x10000 + (codes[1] - 0xD800) * 0x400 + (codes[2] - 0xDC00)
        intToUtf8(codes)
    }, "", USE.NAMES = FALSE)
    regmatches(s, m) <- list(decoded)
    s
}

# A number of a parsed object (NA when absent or null), and three of them.
json_number <- function(x) if (is.numeric(x) && length(x) == 1L) x else NA_real_
json_triple <- function(x) {
    if (!is.list(x) || length(x) != 3L) return(rep(NA_real_, 3L))
    vapply(x, json_number, 0)
}
json_text <- function(x) if (is.character(x) && length(x) == 1L) x else ""
