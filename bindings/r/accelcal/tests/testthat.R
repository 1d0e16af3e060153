# SPDX-License-Identifier: GPL-3.0-or-later
# The tests run accelcal-cli: ACCELCAL_CLI names it, or it is on the PATH (else they skip).
library(testthat)
library(accelcal)

test_check("accelcal")
