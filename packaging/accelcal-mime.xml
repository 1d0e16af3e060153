<?xml version="1.0" encoding="UTF-8"?>
<!-- SPDX-License-Identifier: GPL-3.0-or-later -->
<!-- The device recordings accelcal opens, for shared-mime-info: file managers then
     offer accelcal for them, found by their first bytes (the same ones accelcal's own
     detection reads, docs/formats.md), not only by their names. -->
<mime-info xmlns="http://www.freedesktop.org/standards/shared-mime-info">
  <mime-type type="application/x-axivity-cwa">
    <comment>Axivity accelerometer recording</comment>
    <acronym>CWA</acronym>
    <expanded-acronym>Continuous Wave Accelerometer</expanded-acronym>
    <generic-icon name="application-x-generic"/>
    <!-- The header packet: "MD", then its length, 1020, little-endian. -->
    <magic priority="60">
      <match type="string" offset="0" value="MD\xfc\x03"/>
    </magic>
    <glob pattern="*.cwa"/>
  </mime-type>
  <mime-type type="application/x-geneactiv-bin">
    <comment>GENEActiv accelerometer recording</comment>
    <generic-icon name="application-x-generic"/>
    <!-- A text header: "Device Identity", then "Device Type:GENEActiv" within its first
         lines (the Activinsights Band shares the layout but is another device). -->
    <magic priority="60">
      <match type="string" offset="0" value="Device Identity">
        <match type="string" offset="17:96" value="Device Type:GENEActiv"/>
      </match>
    </magic>
  </mime-type>
  <mime-type type="application/x-actigraph-gt3x">
    <comment>ActiGraph accelerometer recording</comment>
    <sub-class-of type="application/zip"/>
    <generic-icon name="application-x-generic"/>
    <!-- A zip archive whose first entry is one the devices write first: log.bin
         (GT3X+, wGT3X-BT, GT9X), activity.bin (NHANES-era GT3X+), epoch.bin, or the
         NEO's autorun.inf; info.txt where an archive was repacked. -->
    <magic priority="60">
      <match type="string" offset="0" value="PK\x03\x04">
        <match type="string" offset="30" value="log.bin"/>
        <match type="string" offset="30" value="activity.bin"/>
        <match type="string" offset="30" value="epoch.bin"/>
        <match type="string" offset="30" value="autorun.inf"/>
        <match type="string" offset="30" value="info.txt"/>
      </match>
    </magic>
    <glob pattern="*.gt3x"/>
  </mime-type>
</mime-info>
