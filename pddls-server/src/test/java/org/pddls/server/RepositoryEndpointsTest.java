package org.pddls.server;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertNotEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import jakarta.json.Json;
import jakarta.json.JsonObject;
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
import org.pddls.repository.RepositoryListing;
import org.pddls.repository.SkillFilter;
import org.pddls.repository.SkillRepository;

/**
 * {@code GET /skills}, {@code POST /domains} and {@code DELETE /domains/{name}} against a real server with an
 * embedded repository: the listing is {@code pddls repo list --format json}'s, writes need the token, bad
 * content leaves the repository as it was, and a write is what the next plan query selects from.
 */
class RepositoryEndpointsTest {

  static final String TOKEN = "s3cret";
  static final String[] AUTH = {"Authorization", "Bearer " + TOKEN};
  static final Path SCENARIO = Scenes.fixtures().resolve("scenarios/skill-repository");

  @TempDir static Path dir;
  static SkillRepository repository;
  static PlanningServer server;
  static Client client;

  @BeforeAll
  static void start() {
    repository = SkillRepository.open(dir.resolve("repo"));
    repository.add(List.of(SCENARIO.resolve("arm-domain.pddls"), SCENARIO.resolve("peg-tool-domain.pddls"),
        SCENARIO.resolve("painter-domain.pddls"), SCENARIO.resolve("alignment.ttl")), null, ErrorHandler.silent());
    server = PlanningServer.start(ServerSettings.builder().port(0).workers(2).token(TOKEN).build(),
        Optional.of(new RepositorySkills(repository)));
    client = new Client(server.uri());
  }

  @AfterAll
  static void stop() {
    server.close();
    repository.close();
  }

  static String encoded(String segment) {
    return URLEncoder.encode(segment, StandardCharsets.UTF_8);
  }

  static Client.Reply planQuery() {
    return client.post("/plan", Json.createObjectBuilder()
        .add("problem", Scenes.scenario("skill-repository", "problem.pddls")).add("format", "json").build(), AUTH);
  }

  static String listing() {
    Client.Reply r = client.get("/skills");
    assertEquals(200, r.code(), r.body());
    return r.body();
  }

  @Test
  void theListingIsTheCommandsJson() {
    JsonObject listed = client.get("/skills").json();
    assertEquals(RepositoryListing.of(repository, new SkillFilter(null, null)), listed);
    assertTrue(listed.getJsonArray("skills").toString().contains("\"iri\":\"http://arm-co.example/skills#pick\""),
        listed.toString());
    assertEquals(List.of("iri", "name", "domain", "publisher", "version", "parameterTypes", "requires", "adds",
        "deletes"), List.copyOf(listed.getJsonArray("skills").getJsonObject(0).keySet()));
    assertEquals("alignment.ttl", listed.getJsonArray("knowledge").getJsonObject(0).getString("file"));
    JsonObject filtered = client.get("/skills?publisher=" + encoded("http://arm-co.example/skills#")).json();
    assertTrue(filtered.getJsonArray("skills").stream().allMatch(s -> s.toString().contains("arm-co")),
        filtered.toString());
  }

  @Test
  void oneSkillByItsPercentEncodedIri() {
    Client.Reply r = client.get("/skills/" + encoded("http://arm-co.example/skills#pick"));
    assertEquals(200, r.code(), r.body());
    assertEquals("http://arm-co.example/skills#pick", r.json().getString("iri"));
    assertEquals("pick", r.json().getString("name"));
    Client.Reply unknown = client.get("/skills/" + encoded("http://arm-co.example/skills#juggle"));
    assertEquals(404, unknown.code(), unknown.body());
    assertTrue(unknown.body().contains("repo-no-such-skill"), unknown.body());
  }

  @Test
  void anAddedDomainIsSelectedByTheNextPlanQueryAndARemovedOneNoLonger() {
    Client.Reply before = planQuery();
    assertNotEquals("solved", before.json().getString("status"), before.body());

    Client.Reply added = client.post("/domains?file=mobile-base-domain.pddls", "text/plain",
        Scenes.read(SCENARIO.resolve("mobile-base-domain.pddls")), AUTH);
    assertEquals(201, added.code(), added.body());
    assertEquals("added", added.json().getString("status"));
    assertEquals("mobile-base", added.json().getJsonArray("added").getJsonObject(0).getString("name"));
    assertTrue(listing().contains("http://base-motion.example/skills#drive"));

    Client.Reply solved = planQuery();
    assertEquals("solved", solved.json().getString("status"), solved.body());
    assertTrue(solved.json().getJsonObject("plan").getJsonArray("steps").toString().contains("drive"),
        solved.body());

    Client.Reply again = client.post("/domains?file=mobile-base-domain.pddls", "text/plain",
        Scenes.read(SCENARIO.resolve("mobile-base-domain.pddls")), AUTH);
    assertEquals(200, again.code(), again.body());
    assertEquals("unchanged", again.json().getString("status"));

    Client.Reply removed = client.delete("/domains/mobile-base", AUTH);
    assertEquals(200, removed.code(), removed.body());
    assertTrue(removed.json().getJsonArray("removed").getString(0).startsWith("mobile-base"), removed.body());
    assertFalse(listing().contains("base-motion.example"));
    Client.Reply after = planQuery();
    assertNotEquals("solved", after.json().getString("status"), after.body());
    assertFalse(after.body().contains("\"drive"), after.body());

    Client.Reply gone = client.delete("/domains/mobile-base", AUTH);
    assertEquals(404, gone.code(), gone.body());
    assertTrue(gone.body().contains("repo-nothing-removed"), gone.body());
  }

  @Test
  void badContentIs422WithDiagnosticsAndTheRepositoryUnchanged() {
    String listed = listing();
    Client.Reply syntax = client.post("/domains?file=broken.pddls", "text/plain",
        "(define (domain broken)\n  (:predicates (p ?x)\n  (:action a :parameters (?x) :effect (p ?x))", AUTH);
    assertEquals(422, syntax.code(), syntax.body());
    assertEquals("invalid", syntax.json().getString("status"));
    JsonObject d = syntax.json().getJsonArray("diagnostics").getJsonObject(0);
    assertEquals("broken.pddls", d.getString("source"), syntax.body());
    assertTrue(d.getInt("line") > 0, syntax.body());

    Client.Reply problem = client.post("/domains", "text/plain",
        Scenes.scenario("skill-repository", "problem.pddls"), AUTH);
    assertEquals(422, problem.code(), problem.body());
    assertTrue(problem.body().contains("repo-not-a-domain"), problem.body());

    Client.Reply turtle = client.post("/domains?file=bad.ttl", "text/turtle", "@prefix : <urn:x#> .\n:a :b", AUTH);
    assertEquals(422, turtle.code(), turtle.body());
    assertTrue(turtle.body().contains("bad.ttl"), turtle.body());
    assertEquals(listed, listing());
  }

  @Test
  void knowledgeIsAddedAndRemovedByItsFileName() {
    String kb = "@prefix cell: <http://example.org/cell#> .\ncell:s3 a cell:Station .\n";
    Client.Reply added = client.post("/domains?file=stations.ttl", "text/turtle", kb, AUTH);
    assertEquals(201, added.code(), added.body());
    assertEquals("stations.ttl", added.json().getJsonArray("knowledge").getJsonObject(0).getString("file"));
    assertTrue(listing().contains("\"file\":\"stations.ttl\""));
    Client.Reply removed = client.delete("/domains/stations.ttl", AUTH);
    assertEquals(200, removed.code(), removed.body());
    assertFalse(listing().contains("stations.ttl"));
  }

  @Test
  void writesNeedTheTokenAndAKnownMediaType() {
    String listed = listing();
    String text = Scenes.read(SCENARIO.resolve("mobile-base-domain.pddls"));
    Client.Reply noToken = client.post("/domains", "text/plain", text);
    assertEquals(401, noToken.code(), noToken.body());
    assertEquals(401, client.post("/domains", "text/plain", text, "Authorization", "Bearer s3cres").code());
    assertEquals(401, client.delete("/domains/arm").code());
    Client.Reply media = client.post("/domains", "application/octet-stream", text, AUTH);
    assertEquals(415, media.code(), media.body());
    Client.Reply name = client.post("/domains?file=../x.pddls", "text/plain", text, AUTH);
    assertEquals(400, name.code(), name.body());
    assertEquals(listed, listing());
  }

  @Test
  void withoutARepositoryOrATokenTheEndpointsSaySo() {
    try (PlanningServer bare = PlanningServer.start(ServerSettings.builder().port(0).workers(1).build())) {
      Client c = new Client(bare.uri());
      Client.Reply skills = c.get("/skills");
      assertEquals(404, skills.code(), skills.body());
      assertTrue(skills.body().contains("no-repository"), skills.body());
      assertEquals(404, c.post("/domains", "text/plain", "(define (domain d))").code());
      assertEquals(404, c.get("/repo/sparql?query=" + encoded("ASK {}")).code());
    }
    try (PlanningServer open = PlanningServer.start(ServerSettings.builder().port(0).workers(1).build(),
        Optional.of(new RepositorySkills(repository)))) {
      Client c = new Client(open.uri());
      assertEquals(200, c.get("/skills").code());
      Client.Reply write = c.post("/domains", "text/plain", Scenes.read(SCENARIO.resolve("mobile-base-domain.pddls")));
      assertEquals(403, write.code(), write.body());
      assertTrue(write.body().contains("repo-writes-disabled"), write.body());
    }
  }

  @Test
  void remoteContextsAndImportsStayDenied() {
    String listed = listing();
    String here = server.uri().resolve("/repo/data?default").toString();
    Client.Reply context = client.post("/domains?file=remote.pddls", "text/plain",
        "(define (domain remote)\n  (:context \"" + server.uri().resolve("/openapi.json") + "\")\n"
            + "  (:predicates (p ?x)))\n", AUTH);
    assertEquals(422, context.code(), context.body());
    assertTrue(context.body().contains("context-unavailable"), context.body());
    Client.Reply imports = client.post("/domains?file=imports.ttl", "text/turtle",
        "@prefix owl: <http://www.w3.org/2002/07/owl#> .\n<urn:pddls:test:o> a owl:Ontology ; owl:imports <"
            + here + "> .\n", AUTH);
    assertEquals(422, imports.code(), imports.body());
    assertTrue(imports.body().contains("import-unresolved"), imports.body());
    assertEquals(listed, listing());
  }

  /** The alignment maps the arm's grasp to the cell's holding: without it in the warm knowledge, no plan. */
  @Test
  void knowledgeWrittenIsInEveryWorkersWarmKnowledgeBeforeTheAnswer(@TempDir Path other) {
    try (SkillRepository repo = SkillRepository.open(other.resolve("repo"))) {
      repo.add(List.of(SCENARIO.resolve("arm-domain.pddls"), SCENARIO.resolve("peg-tool-domain.pddls"),
          SCENARIO.resolve("mobile-base-domain.pddls")), null, ErrorHandler.silent());
      try (PlanningServer s = PlanningServer.start(ServerSettings.builder().port(0).workers(2).token(TOKEN).build(),
          Optional.of(new RepositorySkills(repo)))) {
        Client c = new Client(s.uri());
        JsonObject query = Json.createObjectBuilder()
            .add("problem", Scenes.scenario("skill-repository", "problem.pddls")).add("format", "json").build();
        assertNotEquals("solved", c.post("/plan", query, AUTH).json().getString("status"));
        Client.Reply added = c.post("/domains?file=alignment.ttl", "text/turtle",
            Scenes.read(SCENARIO.resolve("alignment.ttl")), AUTH);
        assertEquals(201, added.code(), added.body());
        // Both workers: two plan queries at once, each must find the alignment in its worker's knowledge.
        List<Client.Reply> replies = List.of(query, query).parallelStream().map(q -> c.post("/plan", q, AUTH))
            .toList();
        for (Client.Reply r : replies) {
          assertEquals("solved", r.json().getString("status"), r.body());
        }
        assertEquals(200, c.delete("/domains/alignment.ttl", AUTH).code());
        assertNotEquals("solved", c.post("/plan", query, AUTH).json().getString("status"));
      }
    }
  }

  @Test
  void theOpenApiDocumentDescribesTheRepositoryEndpoints() {
    JsonObject paths = client.get("/openapi.json").json().getJsonObject("paths");
    for (String path : List.of("/ask", "/skills", "/skills/{iri}", "/domains", "/domains/{name}", "/repo/sparql",
        "/repo/data")) {
      assertTrue(paths.containsKey(path), path);
    }
    assertTrue(paths.getJsonObject("/domains").getJsonObject("post").getJsonObject("responses").containsKey("422"));
    assertFalse(paths.getJsonObject("/ask").getJsonObject("post").getJsonObject("responses").containsKey("501"));
  }
}
