<?xml version="1.0" encoding="UTF-8"?>
<!-- The file type of Headway projects, installed to share/mime/packages/headway.xml. -->
<mime-info xmlns="http://www.freedesktop.org/standards/shared-mime-info">
  <mime-type type="application/x-headway-project">
    <comment>Headway project</comment>
    <sub-class-of type="application/json"/>
    <generic-icon name="headway"/>
    <glob pattern="*.headway"/>
  </mime-type>
</mime-info>
