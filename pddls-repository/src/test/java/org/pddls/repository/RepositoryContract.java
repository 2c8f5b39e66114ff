package org.pddls.repository;

import static org.junit.jupiter.api.Assertions.assertArrayEquals;
import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.List;
import java.util.Set;
import java.util.stream.Collectors;
import org.junit.jupiter.api.AfterEach;
import org.junit.jupiter.api.BeforeEach;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.pddls.core.diag.ErrorHandler;
import org.pddls.core.diag.InputException;
import org.pddls.core.model.Structure;
import org.pddls.core.plan.Plan;
import org.pddls.planner.EmbeddedPlanner;
import org.pddls.planner.PlanningResult;

/**
 * The repository suite, run against every store kind: each subclass gives a fresh, empty repository. The
 * stores are real (TDB2 in a folder, Fuseki over TDB2 on a loopback port); nothing is mocked.
 */
abstract class RepositoryContract {

  @TempDir Path work;

  SkillRepository repo;

  /** A new, empty repository of this kind. */
  abstract SkillRepository newRepository() throws Exception;

  /** Another client of the store {@link #repo} is in (it is not closed by the test). */
  abstract SkillRepository anotherClient() throws Exception;

  @BeforeEach
  void open() throws Exception {
    repo = newRepository();
  }

  @AfterEach
  void close() {
    repo.close();
  }

  private static final ErrorHandler SILENT = ErrorHandler.silent();

  @Test
  void catalogListsEverySkillWithIrisPublisherVersionAndParameterTypes() {
    AddResult added = repo.add(Scenario.all(), null, SILENT);
    assertEquals(4, added.added().size());
    assertEquals(1, added.knowledge().size());
    List<SkillEntry> skills = repo.skills(SkillFilter.ALL);
    assertEquals(Set.of("pick", "place", "insert-peg", "drive", "deliver-by-trailer", "spray", "bake"),
        skills.stream().map(SkillEntry::name).collect(Collectors.toSet()));
    SkillEntry pick = skills.stream().filter(s -> s.name().equals("pick")).findFirst().orElseThrow();
    assertEquals("http://arm-co.example/skills#pick", pick.iri());
    assertEquals("pick-and-place-arm", pick.domain());
    assertEquals("http://arm-co.example/skills#", pick.publisher());
    assertEquals(1, pick.version());
    assertEquals(List.of("http://example.org/cell#Part", "http://example.org/cell#Station"), pick.parameterTypes());
    assertEquals(List.of("http://arm-co.example/skills#grasped"), pick.adds());
    assertTrue(pick.requires().contains("http://example.org/cell#baseAt"));
    assertTrue(pick.deletes().contains("http://example.org/cell#partAt"));
    assertTrue(pick.requirements().contains(":typing"));
    assertEquals(List.of("alignment.ttl"), repo.knowledge().stream().map(KnowledgeEntry::fileName).toList());
    // Filters: by an added predicate, by publisher.
    assertEquals(List.of("place", "deliver-by-trailer").stream().sorted().toList(),
        repo.skills(new SkillFilter("http://example.org/cell#partAt", null)).stream().map(SkillEntry::name)
            .sorted().toList());
    assertEquals(2, repo.skills(new SkillFilter(null, "http://coat-works.example/skills#")).size());
  }

  @Test
  void identicalContentIsANoOpAndChangedContentReplacesItWithTheNextVersion() throws Exception {
    repo.add(List.of(Scenario.ARM), null, SILENT);
    AddResult again = repo.add(List.of(Scenario.ARM), null, SILENT);
    assertEquals(1, again.unchanged().size());
    assertEquals(0, again.triples());
    Path changed = work.resolve("arm-domain.pddls");
    Files.writeString(changed, Files.readString(Scenario.ARM).replace("(:action place", "(:action put-down"));
    AddResult replaced = repo.add(List.of(changed), null, SILENT);
    assertEquals(1, replaced.replaced().size());
    assertEquals(2, replaced.replaced().get(0).version());
    assertEquals(1, repo.domains().size());
    assertEquals(Set.of("pick", "put-down"),
        repo.skills(SkillFilter.ALL).stream().map(SkillEntry::name).collect(Collectors.toSet()));
    assertTrue(repo.skills(SkillFilter.ALL).stream().allMatch(s -> s.version() == 2));
  }

  @Test
  void oneBadFileAndNothingIsWritten() throws Exception {
    repo.add(List.of(Scenario.PAINTER), null, SILENT);
    Path bad = work.resolve("broken.pddls");
    Files.writeString(bad, "(define (domain broken) (:predicates (p)) (:action a :effect (q)))");
    Path badKb = work.resolve("broken.ttl");
    Files.writeString(badKb, "@prefix x: <http://x#> . x:a x:b ");
    InputException e = assertThrows(InputException.class,
        () -> repo.add(List.of(Scenario.ARM, bad, badKb, Scenario.ALIGNMENT), null, SILENT));
    assertTrue(e.errors().stream().anyMatch(d -> d.span().file().endsWith("broken.pddls")), e::getMessage);
    assertTrue(e.errors().stream().anyMatch(d -> d.span().file().endsWith("broken.ttl")), e::getMessage);
    assertEquals(List.of("painting-cell"), repo.domains().stream().map(DomainEntry::name).toList());
    assertTrue(repo.knowledge().isEmpty());
  }

  @Test
  void inconsistentKnowledgeIsRefusedAndNothingIsWritten() throws Exception {
    Path bad = work.resolve("contradiction.ttl");
    Files.writeString(bad, """
        @prefix owl: <http://www.w3.org/2002/07/owl#> .
        @prefix x: <http://example.org/x#> .
        x:A owl:disjointWith x:B .
        x:thing a x:A , x:B .
        """);
    assertThrows(InputException.class, () -> repo.add(List.of(Scenario.ARM, bad), null, SILENT));
    assertTrue(repo.domains().isEmpty());
  }

  @Test
  void exportGivesBackEveryDomainByteForByteAndKnowledgeAsTurtle() throws Exception {
    repo.add(Scenario.all(), null, SILENT);
    Path out = work.resolve("export");
    repo.export(out);
    for (Path domain : List.of(Scenario.ARM, Scenario.PEG_TOOL, Scenario.BASE, Scenario.PAINTER)) {
      assertArrayEquals(Files.readAllBytes(domain), Files.readAllBytes(out.resolve(domain.getFileName())));
    }
    String turtle = Files.readString(out.resolve("alignment.ttl"));
    assertTrue(turtle.contains("equivalentProperty"), turtle);
  }

  @Test
  void removeDeletesTheDomainAndItsSkills() {
    repo.add(Scenario.all(), null, SILENT);
    List<String> removed = repo.remove("painting-cell");
    assertEquals(1, removed.size());
    assertTrue(repo.skills(SkillFilter.ALL).stream().noneMatch(s -> s.domain().equals("painting-cell")));
    assertEquals(3, repo.domains().size());
    assertTrue(repo.remove("no-such-domain").isEmpty());
    assertEquals(1, repo.remove("alignment.ttl").size());
    assertTrue(repo.knowledge().isEmpty());
  }

  @Test
  void showGivesADomainAsAddedAndASkillAloneInItsDomain() throws Exception {
    repo.add(List.of(Scenario.ARM), null, SILENT);
    assertEquals(Files.readString(Scenario.ARM), repo.show("pick-and-place-arm", SILENT).orElseThrow());
    String pick = repo.show("http://arm-co.example/skills#pick", SILENT).orElseThrow();
    assertTrue(pick.contains("(:action pick"), pick);
    assertFalse(pick.contains("(:action place"), pick);
    assertTrue(repo.show("http://nowhere.example/x", SILENT).isEmpty());
  }

  @Test
  void readOnlyQueriesAnswerAndUpdatesAreRefusedUnexecuted() {
    repo.add(Scenario.all(), null, SILENT);
    QueryResult count = repo.query("PREFIX pddls: <uri:pddls#> SELECT (COUNT(?s) AS ?n) WHERE { GRAPH ?g { ?s a pddls:Skill } }",
        10_000, 1000, "query");
    assertEquals("7", count.rows().get(0).get(0).getLiteralLexicalForm());
    assertTrue(repo.query("ASK { GRAPH ?g { ?s ?p ?o } }", 10_000, 10, "query").ask());
    QueryResult capped = repo.query("SELECT * WHERE { GRAPH ?g { ?s ?p ?o } }", 10_000, 5, "query");
    assertEquals(5, capped.rows().size());
    assertTrue(capped.truncated());
    RepositoryException refused = assertThrows(RepositoryException.class,
        () -> repo.query("DROP ALL", 10_000, 10, "query"));
    assertEquals("repo-update-refused", refused.code());
    assertThrows(RepositoryException.class,
        () -> repo.query("SELECT * WHERE { SERVICE <http://127.0.0.1:9/sparql> { ?s ?p ?o } }", 10_000, 10, "q"));
    assertEquals(4, repo.domains().size());
  }

  /** What rules may not call, queries may not either: java: and script functions, SERVICE inside EXISTS. */
  @Test
  void queriesCallingCodeOrOtherEndpointsAreRefusedUnexecuted() {
    repo.add(Scenario.all(), null, SILENT);
    for (String q : List.of(
        "SELECT ?s WHERE { GRAPH ?g { ?s ?p ?o } FILTER (<java:org.apache.jena.sparql.function.library.sha1sum>(STR(?s)) != '') }",
        "SELECT ?s WHERE { GRAPH ?g { ?s ?p ?o } } ORDER BY (<java:Evil>(?s))",
        "SELECT ?x WHERE { ?x <java:org.apache.jena.sparql.pfunction.library.splitIRI> (?a ?b) }",
        "SELECT ?s WHERE { GRAPH ?g { ?s ?p ?o } FILTER (<http://jena.apache.org/ARQ/jsFunction#f>(?s)) }")) {
      RepositoryException refused = assertThrows(RepositoryException.class, () -> repo.query(q, 10_000, 10, "q"), q);
      assertEquals("repo-function-refused", refused.code(), q);
    }
    RepositoryException service = assertThrows(RepositoryException.class, () -> repo.query(
        "SELECT * WHERE { ?s ?p ?o FILTER EXISTS { SERVICE <http://127.0.0.1:9/sparql> { ?s ?p ?o } } }", 10_000, 10, "q"));
    assertEquals("repo-service-refused", service.code());
    String deep = "SELECT ?s WHERE { " + "{ ".repeat(50_000) + "?s ?p ?o" + " }".repeat(50_000) + " }";
    RepositoryException tooDeep = assertThrows(RepositoryException.class, () -> repo.query(deep, 10_000, 10, "q"));
    assertEquals("repo-bad-query", tooDeep.code());
    assertTrue(tooDeep.getMessage().contains("deeper than 1000 levels at line 1, column"), tooDeep::getMessage);
  }

  @Test
  void aPlanQuerySelectsTheRelevantSkillsOfThreeVendorsAndNotThePainters() {
    repo.add(Scenario.all(), null, SILENT);
    PlanQueryResult r = PlanQuery.builder(repo).problem(Scenario.problem()).build().run(SILENT);
    SkillSelection s = r.selection();
    assertEquals("peg-insertion", s.primaryDomain().name());
    assertEquals(Set.of("insert-peg", "pick", "place", "drive"),
        s.selected().stream().map(SelectedSkill::name).collect(Collectors.toSet()));
    assertEquals(7, s.considered());
    assertEquals(3, s.notSelected());
    assertEquals(List.of("http://base-motion.example/skills#deliverByTrailer"), s.dropped());
    SelectedSkill pick = s.selected().stream().filter(x -> x.name().equals("pick")).findFirst().orElseThrow();
    assertEquals("http://arm-co.example/skills#grasped", pick.neededPredicate());
    assertEquals("http://arm-co.example/skills#", pick.publisher());
    assertEquals(1, pick.version());
    assertEquals("peg-insertion", r.resolution().domain().name());
    assertEquals(Set.of("insert-peg", "pick", "place", "drive"),
        r.resolution().domain().structures().stream().map(Structure::name).collect(Collectors.toSet()));
    PlanningResult planned = EmbeddedPlanner.create().plan(r.resolution().domain(), r.resolution().problem());
    Plan plan = ((PlanningResult.Solved) planned).plan();
    assertEquals(3, plan.length(), plan::toString);
  }

  @Test
  void skillsAllTakesEverySkillAndPickedTakesThoseNamed() {
    repo.add(Scenario.all(), null, SILENT);
    SkillSelection all = PlanQuery.builder(repo).problem(Scenario.problem()).skills(SkillChoice.ALL).build()
        .select(SILENT);
    assertEquals(7, all.selected().size());
    SkillSelection picked = PlanQuery.builder(repo).problem(Scenario.problem())
        .skills(SkillChoice.parse("http://arm-co.example/skills#pick,http://base-motion.example/skills#drive"))
        .build().select(SILENT);
    assertEquals(Set.of("insert-peg", "pick", "drive"),
        picked.selected().stream().map(SelectedSkill::name).collect(Collectors.toSet()));
    assertThrows(RepositoryException.class, () -> PlanQuery.builder(repo).problem(Scenario.problem())
        .skills(SkillChoice.parse("http://nowhere.example/x")).build().select(SILENT));
  }

  @Test
  void aProblemWhoseDomainIsNotInTheRepositoryIsAClearError() {
    repo.add(List.of(Scenario.ARM), null, SILENT);
    RepositoryException e = assertThrows(RepositoryException.class,
        () -> PlanQuery.builder(repo).problem(Scenario.problem()).build().run(SILENT));
    assertEquals("repo-unknown-domain", e.code());
  }

  @Test
  void aPlanQuerySeesEveryChangeAlsoOneByAnotherClient() throws Exception {
    repo.add(Scenario.all(), null, SILENT);
    PlanQuery query = PlanQuery.builder(repo).problem(Scenario.problem()).build();
    assertTrue(names(query.select(SILENT)).contains("drive"));
    assertTrue(names(query.select(SILENT)).contains("drive"), "the same answer from what the query kept");
    SkillRepository other = anotherClient();
    assertEquals(1, other.remove("mobile-base").size());
    SkillSelection without = query.select(SILENT);
    assertFalse(names(without).contains("drive"), names(without)::toString);
    assertEquals(5, without.considered());
    other.add(List.of(Scenario.BASE), null, SILENT);
    assertTrue(names(query.select(SILENT)).contains("drive"));
    repo.remove("mobile-base");
    assertFalse(names(query.select(SILENT)).contains("drive"), "a change by this client is seen too");
  }

  private static Set<String> names(SkillSelection s) {
    return s.selected().stream().map(SelectedSkill::name).collect(Collectors.toSet());
  }
}
