<?xml version="1.0" encoding="UTF-8"?>
<mime-info xmlns="http://www.freedesktop.org/standards/shared-mime-info">
  <mime-type type="application/x-telar-scene">
    <comment>Telar scene</comment>
    <comment xml:lang="es">Escena de Telar</comment>
    <sub-class-of type="application/json"/>
    <glob pattern="*.telar"/>
  </mime-type>
</mime-info>
