package org.pddls.reasoning.kb;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import org.apache.jena.graph.Triple;
import org.apache.jena.vocabulary.RDF;
import org.apache.jena.vocabulary.RDFS;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.ValueSource;
import org.pddls.core.diag.ErrorHandler;

class ImportsTest {

  private static final Triple PYRAMID_IS_SHAPE =
      Triple.create(KbFixtures.uri(KbFixtures.EX + "Pyramid"), RDFS.subClassOf.asNode(), KbFixtures.uri(KbFixtures.EX + "Shape"));
  private static final Triple SHAPE_IS_CLASS =
      Triple.create(KbFixtures.uri(KbFixtures.EX + "Shape"), RDF.type.asNode(),
          KbFixtures.uri("http://www.w3.org/2002/07/owl#Class"));

  @ParameterizedTest(name = "imports resolved through a {0}")
  @ValueSource(strings = {"catalog", "folder"})
  void importClosureIsReadLocally(String how) {
    KnowledgeSettings.Builder s = KnowledgeSettings.builder();
    if (how.equals("catalog")) {
      s.catalog(KbFixtures.file("imports/catalog-v001.xml"));
    } else {
      s.importFolder(KbFixtures.file("imports/folder"));
    }
    KnowledgeBase kb =
        KnowledgeBase.builder().settings(s.build()).add(KbFixtures.file("imports/main.ttl")).build(ErrorHandler.silent());
    assertTrue(kb.graph().contains(PYRAMID_IS_SHAPE));
    assertTrue(kb.graph().contains(SHAPE_IS_CLASS));
    assertEquals(
        List.of("", "http://example.org/onto/shapes", "http://example.org/onto/base"),
        kb.sources().stream().map(KnowledgeSource::importedAs).toList());
    assertEquals("http://example.org/onto/shapes", kb.sourcesOf(PYRAMID_IS_SHAPE).get(0).importedAs());
  }

  @Test
  void unresolvedImportIsAnErrorNamingTheIri() {
    KnowledgeException e =
        assertThrows(KnowledgeException.class,
            () -> KnowledgeBase.builder().add(KbFixtures.file("imports/main.ttl")).build(ErrorHandler.silent()));
    assertEquals("import-unresolved", e.errors().get(0).code());
    assertTrue(e.getMessage().contains("http://example.org/onto/shapes"), e::getMessage);
  }

  @Test
  void remoteImportIsRefusedWithoutARequest() throws Exception {
    try (LoopbackServer server = new LoopbackServer("<urn:x> <urn:p> <urn:y> .")) {
      String text = "<urn:o> a <http://www.w3.org/2002/07/owl#Ontology> ; "
          + "<http://www.w3.org/2002/07/owl#imports> <" + server.base() + "onto> .";
      KnowledgeBase.Builder b = KnowledgeBase.builder().add("main.ttl", text, KnowledgeFormat.TURTLE, null);
      KnowledgeException e = assertThrows(KnowledgeException.class, () -> b.build(ErrorHandler.silent()));
      assertEquals("import-unresolved", e.errors().get(0).code());
      assertEquals(0, server.requests());
    }
  }

  @Test
  void remoteImportUnderAnAllowedPrefixIsFetched() throws Exception {
    try (LoopbackServer server = new LoopbackServer("<urn:x> <urn:p> <urn:y> .")) {
      String text = "<urn:o> <http://www.w3.org/2002/07/owl#imports> <" + server.base() + "onto> .";
      KnowledgeBase kb = KnowledgeBase.builder()
          .settings(KnowledgeSettings.builder().allowRemoteImports(server.base()).build())
          .add("main.ttl", text, KnowledgeFormat.TURTLE, null)
          .build(ErrorHandler.silent());
      assertTrue(kb.graph().contains(
          Triple.create(KbFixtures.uri("urn:x"), KbFixtures.uri("urn:p"), KbFixtures.uri("urn:y"))));
      assertEquals(1, server.requests());
    }
  }

  @Test
  void jsonLdRemoteContextIsRefusedWithoutARequest() throws Exception {
    try (LoopbackServer server = new LoopbackServer("{}")) {
      String text = "{\"@context\": \"" + server.base() + "ctx.jsonld\", \"@id\": \"urn:a\", \"p\": \"v\"}";
      KnowledgeBase.Builder b = KnowledgeBase.builder().add("data.jsonld", text, KnowledgeFormat.JSON_LD, null);
      assertThrows(KnowledgeException.class, () -> b.build(ErrorHandler.silent()));
      assertEquals(0, server.requests());
    }
  }

  @Test
  void owlApiFormatsDoNotFetchTheirImports() throws Exception {
    try (LoopbackServer server = new LoopbackServer("<urn:x> <urn:p> <urn:y> .")) {
      String text = "Ontology(<urn:o> Import(<" + server.base() + "onto>))";
      KnowledgeBase.Builder b = KnowledgeBase.builder().add("main.ofn", text, KnowledgeFormat.OWL_FUNCTIONAL, null);
      assertThrows(KnowledgeException.class, () -> b.build(ErrorHandler.silent()));
      assertEquals(0, server.requests());
    }
  }

  /** Prefixes are compared by IRI components: user information, a longer port or a climbing path do not pass. */
  @ParameterizedTest(name = "{0}")
  @ValueSource(strings = {"userinfo", "port", "dot-dot"})
  void remoteImportOutsideTheAllowedPrefixIsRefusedWithoutARequest(String trick) throws Exception {
    try (LoopbackServer server = new LoopbackServer("<urn:x> <urn:p> <urn:y> .")) {
      String base = server.base();                                  // http://127.0.0.1:PORT/
      String hostPort = base.substring("http://".length(), base.length() - 1);
      String port = hostPort.substring(hostPort.indexOf(':') + 1);
      String allowed = switch (trick) {
        case "userinfo" -> "http://example.org@" + hostPort + "/";   // refused as a prefix: user information
        case "port" -> "http://127.0.0.1:" + port.substring(0, port.length() - 1) + "/";
        default -> base + "allowed/";
      };
      String imported = trick.equals("dot-dot") ? base + "allowed/../secret/onto" : base + "onto";
      String text = "<urn:o> a <http://www.w3.org/2002/07/owl#Ontology> ; "
          + "<http://www.w3.org/2002/07/owl#imports> <" + imported + "> .";
      KnowledgeBase.Builder b = KnowledgeBase.builder()
          .settings(KnowledgeSettings.builder().allowRemoteImports(allowed).build())
          .add("main.ttl", text, KnowledgeFormat.TURTLE, null);
      KnowledgeException e = assertThrows(KnowledgeException.class, () -> b.build(ErrorHandler.silent()));
      assertEquals("import-unresolved", e.errors().get(0).code(), e::getMessage);
      assertEquals(0, server.requests());
    }
  }

  /** A catalog vouches for files in its own folder only: an entry climbing out of it needs an import folder. */
  @Test
  void catalogEntryOutsideItsFolderIsNotRead(@org.junit.jupiter.api.io.TempDir java.nio.file.Path dir)
      throws Exception {
    java.nio.file.Path catalogs = java.nio.file.Files.createDirectories(dir.resolve("catalogs"));
    java.nio.file.Path secret = java.nio.file.Files.createDirectories(dir.resolve("secret"));
    java.nio.file.Files.writeString(secret.resolve("onto.ttl"), "<urn:x> <urn:p> <urn:y> .");
    java.nio.file.Files.writeString(catalogs.resolve("catalog-v001.xml"),
        "<catalog xmlns=\"urn:oasis:names:tc:entity:xmlns:xml:catalog\">"
            + "<uri name=\"http://example.org/onto/secret\" uri=\"../secret/onto.ttl\"/></catalog>");
    String text = "<urn:o> a <http://www.w3.org/2002/07/owl#Ontology> ; "
        + "<http://www.w3.org/2002/07/owl#imports> <http://example.org/onto/secret> .";
    KnowledgeBase.Builder refused = KnowledgeBase.builder()
        .settings(KnowledgeSettings.builder().catalog(catalogs.resolve("catalog-v001.xml")).build())
        .add("main.ttl", text, KnowledgeFormat.TURTLE, null);
    KnowledgeException e = assertThrows(KnowledgeException.class, () -> refused.build(ErrorHandler.silent()));
    assertTrue(e.getMessage().contains("outside the catalog's folder"), e::getMessage);

    KnowledgeBase allowed = KnowledgeBase.builder()
        .settings(KnowledgeSettings.builder().catalog(catalogs.resolve("catalog-v001.xml")).importFolder(secret).build())
        .add("main.ttl", text, KnowledgeFormat.TURTLE, null)
        .build(ErrorHandler.silent());
    assertTrue(allowed.graph().contains(
        Triple.create(KbFixtures.uri("urn:x"), KbFixtures.uri("urn:p"), KbFixtures.uri("urn:y"))));
  }
}
