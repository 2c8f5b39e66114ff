package org.pddls.server;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.net.URLEncoder;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.util.List;
import java.util.Optional;
import org.junit.jupiter.api.AfterAll;
import org.junit.jupiter.api.BeforeAll;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.pddls.core.diag.ErrorHandler;
import org.pddls.repository.SkillRepository;

/**
 * The repository's dataset as Fuseki publishes it: SPARQL query at {@code /repo/sparql} and Graph Store reads
 * at {@code /repo/data}; every way of sending an update or a graph write is refused and changes nothing, and
 * a query may not call out with {@code SERVICE}.
 */
class RepositoryDatasetTest {

  static final String[] AUTH = {"Authorization", "Bearer s3cret"};
  static final String COUNT = "SELECT (COUNT(*) AS ?n) WHERE { GRAPH ?g { ?s ?p ?o } }";
  static final String INSERTED = "ASK { GRAPH ?g { <urn:pddls:test:x> ?p ?o } }";

  @TempDir static Path dir;
  static SkillRepository repository;
  static PlanningServer server;
  static Client client;

  @BeforeAll
  static void start() {
    Path scenario = Scenes.fixtures().resolve("scenarios/skill-repository");
    repository = SkillRepository.open(dir.resolve("repo"));
    repository.add(List.of(scenario.resolve("arm-domain.pddls"), scenario.resolve("alignment.ttl")), null,
        ErrorHandler.silent());
    server = PlanningServer.start(ServerSettings.builder().port(0).workers(1).token("s3cret").build(),
        Optional.of(new RepositorySkills(repository)));
    client = new Client(server.uri());
  }

  @AfterAll
  static void stop() {
    server.close();
    repository.close();
  }

  /**
   * A client of its own for a request Fuseki refuses without reading its body: Jetty then closes the
   * connection, which a shared client would try to reuse.
   */
  static Client fresh() {
    return new Client(server.uri());
  }

  static Client.Reply query(String sparql) {
    return client.get("/repo/sparql?query=" + URLEncoder.encode(sparql, StandardCharsets.UTF_8),
        "Accept", "application/sparql-results+json");
  }

  static String tripleCount() {
    Client.Reply r = query(COUNT);
    assertEquals(200, r.code(), r.body());
    assertTrue(r.body().startsWith("{"), r.body());
    return r.json().getJsonObject("results").getJsonArray("bindings").getJsonObject(0).getJsonObject("n")
        .getString("value");
  }

  @Test
  void queriesAndGraphReadsAnswer() {
    assertTrue(Long.parseLong(tripleCount()) > 0);
    Client.Reply skills = query("SELECT ?g WHERE { GRAPH ?g { ?s ?p ?o } } LIMIT 1");
    assertEquals(200, skills.code(), skills.body());
    String graph = repository.knowledge().get(0).graph();
    Client.Reply data = client.get("/repo/data?graph=" + URLEncoder.encode(graph, StandardCharsets.UTF_8),
        "Accept", "text/turtle");
    assertEquals(200, data.code(), data.body());
    assertTrue(data.body().contains("arm-co.example"), data.body());
  }

  @Test
  void updatesAndGraphWritesAreRefusedAndChangeNothing() {
    String before = tripleCount();
    String update = "INSERT DATA { GRAPH <urn:pddls:test:g> { <urn:pddls:test:x> <urn:pddls:test:p> 1 } }";
    String turtle = "<urn:pddls:test:x> <urn:pddls:test:p> 1 .";
    String graph = URLEncoder.encode(repository.knowledge().get(0).graph(), StandardCharsets.UTF_8);
    List<Client.Reply> refused = List.of(
        fresh().send("POST", "/repo/sparql", "application/sparql-update", update, AUTH),
        fresh().send("POST", "/repo/sparql", "application/x-www-form-urlencoded",
            "update=" + URLEncoder.encode(update, StandardCharsets.UTF_8), AUTH),
        fresh().send("POST", "/repo/update", "application/sparql-update", update, AUTH),
        fresh().send("POST", "/repo", "application/sparql-update", update, AUTH),
        fresh().send("PUT", "/repo/data?graph=urn:pddls:test:g", "text/turtle", turtle, AUTH),
        fresh().send("POST", "/repo/data?graph=urn:pddls:test:g", "text/turtle", turtle, AUTH),
        fresh().send("POST", "/repo", "text/turtle", turtle, AUTH),
        fresh().delete("/repo/data?graph=" + graph, AUTH));
    for (Client.Reply r : refused) {
      assertTrue(r.code() >= 400, () -> r.response().request().method() + " " + r.response().uri() + " answered "
          + r.code() + "\n" + r.body());
    }
    assertEquals(before, tripleCount());
    assertTrue(query(INSERTED).body().contains("false"));
    assertEquals(1, repository.knowledge().size());
  }

  @Test
  void aQueryMayNotCallOutWithService() {
    String inner = server.uri().resolve("/repo/sparql").toString();
    Client.Reply r = query("SELECT * WHERE { SERVICE <" + inner + "> { GRAPH ?g { ?s ?p ?o } } } LIMIT 1");
    assertFalse(r.code() == 200 && r.body().contains("\"s\""), () -> r.code() + "\n" + r.body());
    assertTrue(r.code() >= 400, () -> r.code() + "\n" + r.body());
  }
}
