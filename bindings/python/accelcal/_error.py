# SPDX-License-Identifier: GPL-3.0-or-later
"""accelcal's one exception type (its own module, so that the compiled part can raise it)."""


class Error(Exception):
    """A file that cannot be read or used, or options that cannot be: str(error) is the
    line accelcal-cli prints after "accelcal-cli: error: ".

    Attributes: file (the file concerned, "" when none), where (a place in it: "line
    12", "block 3", "options"; "" for the whole file), problem, hint (what to do, "" when
    there is nothing to say).
    """

    file = ""
    where = ""
    problem = ""
    hint = ""
