<?xml version="1.0" encoding="UTF-8"?>
<mime-info xmlns="http://www.freedesktop.org/standards/shared-mime-info">
  <mime-type type="application/x-telar-scene">
    <comment>Telar scene</comment>
    <comment xml:lang="es">Escena de Telar</comment>
    <sub-class-of type="application/json"/>
    <generic-icon name="telar"/>
    <glob pattern="*.telar"/>
  </mime-type>
  <mime-type type="application/x-telar-recording">
    <comment>Telar recording</comment>
    <comment xml:lang="es">Grabación de Telar</comment>
    <generic-icon name="telar"/>
    <magic priority="60">
      <match type="string" offset="0" value="TELARREC"/>
    </magic>
    <glob pattern="*.telarrec"/>
  </mime-type>
</mime-info>
