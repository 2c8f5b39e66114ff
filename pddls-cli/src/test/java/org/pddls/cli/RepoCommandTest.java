package org.pddls.cli;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;

/** {@code pddls repo ...} and {@code resolve/plan --repo} on the three-vendor cell, in-process. */
class RepoCommandTest {

  @TempDir Path work;
  private String repo;

  private static String file(String name) {
    return Fixtures.path("skill-repository", name);
  }

  @BeforeEach
  void fill() {
    repo = work.resolve("skills").toString();
    CliRun init = CliRun.run("repo", "init", "--repo", repo);
    assertEquals(0, init.exitCode(), init::toString);
    CliRun add = CliRun.run("repo", "add", "--repo", repo, file("arm-domain.pddls"), file("peg-tool-domain.pddls"),
        file("mobile-base-domain.pddls"), file("painter-domain.pddls"), file("alignment.ttl"));
    assertEquals(0, add.exitCode(), add::toString);
    assertTrue(add.err().contains("4 domains added, 0 replaced, 0 unchanged, 1 knowledge file"), add::toString);
  }

  @Test
  void listShowsSkillsAndKnowledgeAsTextAndJson() {
    CliRun text = CliRun.run("repo", "list", "--repo", repo, "--adds", "http://example.org/cell#baseAt");
    assertEquals(0, text.exitCode(), text::toString);
    assertTrue(text.out().contains("http://base-motion.example/skills#drive  drive  domain mobile-base"), text::toString);
    assertFalse(text.out().contains("#spray"), text::toString);
    assertTrue(text.out().contains("alignment.ttl"), text::toString);
    CliRun json = CliRun.run("repo", "list", "--repo", repo, "--format", "json");
    assertTrue(json.out().contains("\"iri\": \"http://coat-works.example/skills#spray\""), json::toString);
  }

  @Test
  void showRemoveQueryAndExport() throws Exception {
    CliRun show = CliRun.run("repo", "show", "--repo", repo, "http://arm-co.example/skills#pick");
    assertEquals(0, show.exitCode(), show::toString);
    assertTrue(show.out().contains("(:action pick"), show::toString);
    assertEquals(2, CliRun.run("repo", "show", "--repo", repo, "http://nowhere.example/x").exitCode());

    CliRun csv = CliRun.run("repo", "query", "--repo", repo, "--format", "csv",
        "PREFIX pddls: <uri:pddls#> SELECT ?name WHERE { GRAPH ?g { ?e pddls:skillName ?name } } ORDER BY ?name");
    assertEquals(0, csv.exitCode(), csv::toString);
    assertTrue(csv.out().startsWith("name\r\nbake\r\ndeliver-by-trailer"), csv::toString);
    CliRun update = CliRun.run("repo", "query", "--repo", repo, "DROP ALL");
    assertEquals(2, update.exitCode(), update::toString);
    assertTrue(update.err().contains("[repo-update-refused]"), update::toString);

    CliRun removed = CliRun.run("repo", "remove", "--repo", repo, "painting-cell");
    assertEquals(0, removed.exitCode(), removed::toString);
    assertEquals(2, CliRun.run("repo", "remove", "--repo", repo, "painting-cell").exitCode());

    Path out = work.resolve("export");
    CliRun export = CliRun.run("repo", "export", "--repo", repo, "--out", out.toString());
    assertEquals(0, export.exitCode(), export::toString);
    assertArrayEquals(Files.readAllBytes(Path.of(file("arm-domain.pddls"))),
        Files.readAllBytes(out.resolve("arm-domain.pddls")));
    assertFalse(Files.exists(out.resolve("painter-domain.pddls")));
  }

  @Test
  void aBadFileIsExit2AndLeavesTheRepositoryUnchanged() throws Exception {
    Path bad = work.resolve("bad.pddls");
    Files.writeString(bad, "(define (domain bad) (:action a :effect (undeclared)))");
    CliRun add = CliRun.run("repo", "add", "--repo", repo, bad.toString());
    assertEquals(2, add.exitCode(), add::toString);
    assertTrue(add.err().contains("bad.pddls"), add::toString);
    assertFalse(add.err().contains("Exception"), add::toString);
    CliRun list = CliRun.run("repo", "list", "--repo", repo);
    assertTrue(list.err().contains("7 skills"), list::toString);
  }

  @Test
  void resolveOverTheRepositoryRecordsTheSelection() throws Exception {
    Path out = work.resolve("resolved");
    CliRun r = CliRun.run("resolve", "--repo", repo, "--problem", file("problem.pddls"), "--out", out.toString());
    assertEquals(0, r.exitCode(), r::toString);
    assertTrue(r.err().contains("4 skills selected (relevant) of 7"), r::toString);
    String domain = Files.readString(out.resolve("domain.pddl"));
    assertTrue(domain.contains("(:action pick"), domain);
    assertFalse(domain.contains("spray"), domain);
    assertFalse(domain.contains("deliver-by-trailer"), domain);
    String report = Files.readString(out.resolve("resolution.jsonld"));
    assertTrue(report.contains("\"pddls:skillsNotSelected\": 3"), report);
    assertTrue(report.contains("\"pddls:selectedFor\": {\"@id\": \"http://arm-co.example/skills#grasped\"}"), report);
    jakarta.json.Json.createReader(new java.io.StringReader(report)).readObject();
  }

  @Test
  void planOverTheRepositoryGivesThreeStepsWithSkillIris() {
    CliRun plan = CliRun.run("plan", "--repo", repo, "--problem", file("problem.pddls"), "--format", "jsonld");
    assertEquals(0, plan.exitCode(), plan::toString);
    assertTrue(plan.out().contains("http://arm-co.example/skills#pick"), plan::toString);
    assertTrue(plan.out().contains("pddls:skillSelection"), plan::toString);
    jakarta.json.Json.createReader(new java.io.StringReader(plan.out())).readObject();
    CliRun text = CliRun.run("plan", "--repo", repo, "--problem", file("problem.pddls"));
    assertEquals(3, text.out().lines().filter(l -> l.startsWith("(")).count(), text::toString);
    CliRun all = CliRun.run("plan", "--repo", repo, "--problem", file("problem.pddls"), "--skills", "all", "--quiet");
    assertEquals(0, all.exitCode(), all::toString);
  }

  @Test
  void domainAndRepoTogetherOrNeitherIsABadUsage() {
    CliRun both = CliRun.run("resolve", "--repo", repo, "--domain", file("arm-domain.pddls"), "--problem",
        file("problem.pddls"));
    assertEquals(2, both.exitCode(), both::toString);
    CliRun neither = CliRun.run("resolve", "--problem", file("problem.pddls"));
    assertEquals(2, neither.exitCode(), neither::toString);
    assertTrue(neither.err().contains("[missing-domain]"), neither::toString);
  }

  @Test
  void anEndpointThatIsDownIsAClearErrorWithinTheTimeout() throws Exception {
    int port;
    try (java.net.ServerSocket s = new java.net.ServerSocket(0, 1, java.net.InetAddress.getLoopbackAddress())) {
      port = s.getLocalPort();
    }
    CliRun down = CliRun.run("repo", "list", "--repo", "http://127.0.0.1:" + port + "/skills", "--connect-timeout", "2");
    assertEquals(2, down.exitCode(), down::toString);
    assertTrue(down.err().contains("[repo-unreachable]"), down::toString);
  }
}
