<?xml version="1.0" encoding="UTF-8"?>
<!-- OASIS XML catalog, as Protégé writes for OWL imports: context IRIs to local files. -->
<catalog xmlns="urn:oasis:names:tc:entity:xmlns:xml:catalog" prefer="public">
  <uri name="https://example.org/contexts/kitchen.jsonld" uri="kitchen.jsonld"/>
  <uri name="https://example.org/contexts/cycle-a.jsonld" uri="cycle-a.jsonld"/>
  <uri name="https://example.org/contexts/cycle-b.jsonld" uri="cycle-b.jsonld"/>
  <rewriteURI uriStartString="https://example.org/shelf/" rewritePrefix="shelf/"/>
</catalog>
