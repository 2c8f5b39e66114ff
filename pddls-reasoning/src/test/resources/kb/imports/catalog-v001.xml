<?xml version="1.0" encoding="UTF-8" standalone="no"?>
<catalog prefer="public" xmlns="urn:oasis:names:tc:entity:xmlns:xml:catalog">
    <uri id="Imports Wizard Entry" name="http://example.org/onto/shapes" uri="shapes-file.ttl"/>
    <uri id="Imports Wizard Entry" name="http://example.org/onto/base" uri="base.ofn"/>
</catalog>
