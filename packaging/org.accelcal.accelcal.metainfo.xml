<?xml version="1.0" encoding="UTF-8"?>
<!-- SPDX-License-Identifier: CC0-1.0 -->
<component type="desktop-application">
  <id>org.accelcal.accelcal</id>
  <metadata_license>CC0-1.0</metadata_license>
  <!-- No licence has been chosen for accelcal yet: this says so until one is. -->
  <project_license>LicenseRef-not-yet-chosen</project_license>
  <name>accelcal</name>
  <summary>Auto-calibrate wrist-worn accelerometer recordings</summary>
  <description>
    <p>
      Wearable accelerometers drift: each axis has an offset and a gain error, both change with
      temperature. accelcal fits them from the recording itself (van Hees et al. 2014, as GGIR's
      g.calibrate does): while the sensor is still it measures gravity only, so the means of still
      windows must lie on the 1 g sphere.
    </p>
    <p>
      Open an Axivity .cwa, GENEActiv .bin, ActiGraph .gt3x, ActiLife CSV or plain CSV recording,
      look at a week of acceleration, set the stillness threshold by eye, fit in the background,
      judge the fit on a 3D view of the still points against the unit sphere, and export the
      corrected recording, the coefficients (JSON, and the CSV GGIR takes as backup.cal.coef) and
      a one-page PNG report. The accelcal-cli command does the same for hundreds of files.
    </p>
  </description>
  <launchable type="desktop-id">org.accelcal.accelcal.desktop</launchable>
  <provides>
    <binary>accelcal</binary>
    <binary>accelcal-cli</binary>
  </provides>
  <categories>
    <category>Science</category>
  </categories>
  <content_rating type="oars-1.1"/>
  <releases>
    <release version="0.1.0" date="2026-12-14"/>
  </releases>
</component>
