package org.pddls.jena.context;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.net.URISyntaxException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.Optional;
import org.junit.jupiter.api.Test;
import org.pddls.core.diag.Diagnostic;
import org.pddls.core.model.Domain;
import org.pddls.core.model.Problem;

class ContextResolverTest {

  private final ContextResolver resolver = ContextResolver.create();
  private final List<Diagnostic> seen = new ArrayList<>();

  @Test
  void ibmStyleTermsBindPredicatesActionsAndObjects() {
    Domain d =
        Fixtures.demoDomain(
            Fixtures.context(
                "clear", "uri:cril/action/clear",
                "available", "uri:cril/action/available",
                "pick-n-insert", "uri:cril/action/pick-n-insert"));
    Problem p =
        Fixtures.problem(
            Fixtures.context(
                "available", "uri:cril/action/available",
                "CylindricalPillar_1", "uri:cril/demo2/CylindricalPillar_1"),
            "CylindricalPillar_1", "SquareHole_6");
    LinkedNames names = resolver.resolve(p, d, seen::add);
    assertEquals(Optional.of("uri:cril/action/available"), names.iriOf(SymbolKind.PREDICATE, "available"));
    assertEquals(Optional.of("uri:cril/action/clear"), names.iriOf(SymbolKind.PREDICATE, "clear"));
    assertEquals(
        Optional.of("uri:cril/action/pick-n-insert"), names.iriOf(SymbolKind.ACTION, "pick-n-insert"));
    assertEquals(
        Optional.of("uri:cril/demo2/CylindricalPillar_1"),
        names.iriOf(SymbolKind.OBJECT, "CylindricalPillar_1"));
    assertEquals(Optional.empty(), names.iriOf(SymbolKind.OBJECT, "SquareHole_6"), "not mapped: no IRI");
    assertEquals(Optional.empty(), names.iriOf(SymbolKind.TYPE, "pillar"));
    assertTrue(seen.isEmpty(), seen::toString);
  }

  @Test
  void compactIrisUsePrefixTerms() {
    LinkedNames names =
        resolver.resolve(
            Fixtures.demoDomain(
                Fixtures.context("k", "http://example.org/kitchen#", "available", "k:Available")),
            seen::add);
    assertEquals(
        Optional.of("http://example.org/kitchen#Available"), names.iriOf(SymbolKind.PREDICATE, "available"));
  }

  @Test
  void aTermUsedAsPrefixIsOneEvenWithoutGenDelim() {
    // JSON-LD 1.1 alone would leave "pddl:available" as an IRI of scheme pddl; PDDLS adds @prefix: true.
    LinkedNames names =
        resolver.resolve(
            Fixtures.demoDomain(Fixtures.context("pddl", "uri:pddl", "available", "pddl:available")),
            seen::add);
    assertEquals(Optional.of("uri:pddlavailable"), names.iriOf(SymbolKind.PREDICATE, "available"));
  }

  @Test
  void vocabGivesEveryUnmappedNameAnIriButNotVariables() {
    LinkedNames names =
        resolver.resolve(
            Fixtures.demoDomain(
                Fixtures.context("@vocab", "http://example.org/v/", "clear", "uri:cril/action/clear")),
            seen::add);
    assertEquals(Optional.of("http://example.org/v/available"), names.iriOf(SymbolKind.PREDICATE, "available"));
    assertEquals(Optional.of("http://example.org/v/pillar"), names.iriOf(SymbolKind.TYPE, "pillar"));
    assertEquals(Optional.of("http://example.org/v/planners-demo2"), names.iriOf(SymbolKind.DOMAIN, "planners-demo2"));
    assertEquals(Optional.of("uri:cril/action/clear"), names.iriOf(SymbolKind.PREDICATE, "clear"));
    assertEquals(Optional.empty(), names.iriOf(SymbolKind.VARIABLE, "?p"));
  }

  @Test
  void variablesGetIrisOnlyFromTheirOwnTerm() {
    LinkedNames names =
        resolver.resolve(Fixtures.demoDomain(Fixtures.context("?p", "http://example.org/var/p")), seen::add);
    assertEquals(Optional.of("http://example.org/var/p"), names.iriOf(SymbolKind.VARIABLE, "?p"));
    assertEquals(Optional.empty(), names.iriOf(SymbolKind.VARIABLE, "?h"));
  }

  @Test
  void baseAppliesToInstanceNamesOnly() {
    Problem p = Fixtures.problem(Fixtures.context("@base", "http://example.org/objects/"), "block-a");
    LinkedNames names = resolver.resolve(p, Fixtures.demoDomain(null), seen::add);
    assertEquals(Optional.of("http://example.org/objects/block-a"), names.iriOf(SymbolKind.OBJECT, "block-a"));
    assertEquals(Optional.of("http://example.org/objects/p1"), names.iriOf(SymbolKind.PROBLEM, "p1"));
    assertEquals(Optional.empty(), names.iriOf(SymbolKind.PREDICATE, "available"), "@base is no vocabulary");
  }

  @Test
  void problemContextOverridesDomainContext() {
    Domain d = Fixtures.demoDomain(Fixtures.context("clear", "http://d.org/clear", "available", "http://d.org/available"));
    Problem p = Fixtures.problem(Fixtures.context("clear", "http://p.org/clear"));
    LinkedNames forProblem = resolver.resolve(p, d, seen::add);
    assertEquals(Optional.of("http://p.org/clear"), forProblem.iriOf(SymbolKind.PREDICATE, "clear"));
    assertEquals(Optional.of("http://d.org/available"), forProblem.iriOf(SymbolKind.PREDICATE, "available"));
    assertEquals(Optional.of("http://d.org/clear"), resolver.resolve(d, seen::add).iriOf(SymbolKind.PREDICATE, "clear"));
  }

  @Test
  void caseInsensitiveMatchWarns() {
    LinkedNames names =
        resolver.resolve(Fixtures.demoDomain(Fixtures.context("Available", "http://x.org/available")), seen::add);
    assertEquals(Optional.of("http://x.org/available"), names.iriOf(SymbolKind.PREDICATE, "available"));
    assertEquals(Optional.of("http://x.org/available"), names.iriOf(SymbolKind.PREDICATE, "AVAILABLE"));
    assertEquals(List.of("term-case"), seen.stream().map(Diagnostic::code).toList());
  }

  @Test
  void anEqualQuestionGetsTheSameAnswerAndWarningsAreNeverSwallowed() {
    Domain d = Fixtures.demoDomain(Fixtures.context("available", "http://d.org/available"));
    Problem p = Fixtures.problem(Fixtures.context("CylindricalPillar_1", "http://p.org/p1"), "CylindricalPillar_1");
    LinkedNames first = resolver.resolve(p, d, seen::add);
    assertEquals(first, resolver.resolve(p, d, seen::add));
    Problem other = Fixtures.problem(Fixtures.context("CylindricalPillar_1", "http://p.org/other"), "CylindricalPillar_1");
    assertEquals(Optional.of("http://p.org/other"),
        resolver.resolve(other, d, seen::add).iriOf(SymbolKind.OBJECT, "CylindricalPillar_1"), "a changed context");
    assertEquals(Optional.of("http://p.org/p1"),
        resolver.resolve(p, d, seen::add).iriOf(SymbolKind.OBJECT, "CylindricalPillar_1"), "and back");
    Domain warned = Fixtures.demoDomain(Fixtures.context("Available", "http://x.org/available"));
    resolver.resolve(warned, seen::add);
    resolver.resolve(warned, seen::add);
    assertEquals(List.of("term-case", "term-case"), seen.stream().map(Diagnostic::code).toList(),
        "a resolution that warned is done again, warning again");
  }

  @Test
  void catalogResolvesReferencesLocally() throws URISyntaxException {
    ContextResolver withCatalog = ContextResolver.create(ContextSettings.builder().catalog(catalog()).build());
    Problem p =
        Fixtures.problem(
            Fixtures.context("<", "https://example.org/contexts/kitchen.jsonld", "cup", "k:Cup"),
            "Spoon", "cup");
    Domain d = Fixtures.demoDomain(Fixtures.context("<", "https://example.org/shelf/robots.jsonld"));
    LinkedNames names = withCatalog.resolve(p, d, seen::add);
    assertEquals(Optional.of("http://example.org/kitchen#Spoon"), names.iriOf(SymbolKind.OBJECT, "Spoon"));
    assertEquals(Optional.of("http://example.org/kitchen#Cup"), names.iriOf(SymbolKind.OBJECT, "cup"));
    assertEquals(Optional.of("http://example.org/robots/clear"), names.iriOf(SymbolKind.PREDICATE, "clear"));
    assertTrue(seen.isEmpty(), seen::toString);
  }

  @Test
  void relativeFileReferenceNeedsAnAllowedFolder() throws URISyntaxException {
    Path folder = catalog().getParent();
    String file = folder.resolve("demo.pddls").toString();
    Domain d = Fixtures.demoDomain(Fixtures.contextIn(file, "<", "shelf/robots.jsonld"));
    ContextResolver allowed = ContextResolver.create(ContextSettings.builder().allowFolder(folder).build());
    assertEquals(
        Optional.of("http://example.org/robots/available"),
        allowed.resolve(d, seen::add).iriOf(SymbolKind.PREDICATE, "available"));
  }

  static Path catalog() throws URISyntaxException {
    return Path.of(ContextResolverTest.class.getResource("/context/catalog/catalog-v001.xml").toURI());
  }
}
