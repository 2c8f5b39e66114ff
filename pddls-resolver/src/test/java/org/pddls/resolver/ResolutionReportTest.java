package org.pddls.resolver;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.nio.file.Files;
import java.nio.file.Path;
import java.nio.file.Paths;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.stream.Stream;
import org.apache.jena.graph.Graph;
import org.apache.jena.graph.Node;
import org.apache.jena.graph.NodeFactory;
import org.apache.jena.rdf.model.Model;
import org.apache.jena.rdf.model.ModelFactory;
import org.apache.jena.rdf.model.RDFList;
import org.apache.jena.rdf.model.Resource;
import org.apache.jena.riot.Lang;
import org.apache.jena.riot.RDFDataMgr;
import org.apache.jena.riot.RDFParser;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.api.io.TempDir;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.MethodSource;
import org.pddls.core.diag.ErrorHandler;
import org.pddls.core.model.Atom;
import org.pddls.core.model.Domain;
import org.pddls.core.model.InitElement;
import org.pddls.core.model.Problem;
import org.pddls.core.parser.ParserSettings;
import org.pddls.core.parser.PddlParser;
import org.pddls.jena.conformance.GraphConformance;
import org.pddls.jena.context.ContextResolver;
import org.pddls.reasoning.pipeline.Provenance;

/** resolution.jsonld is JSON-LD Jena reads without loading anything; the commented problem parses back. */
class ResolutionReportTest {

  private static final String P = "uri:pddls#";
  private static final String RULE = "uri:cril/action/insertable sparql #1";
  private static final ErrorHandler QUIET = d -> {};
  private static final PddlParser PARSER = PddlParser.create(ParserSettings.DEFAULT);

  private static Path fixtures() {
    String configured = System.getProperty("pddls.fixtures");
    return configured != null ? Paths.get(configured) : Paths.get("..", "src", "test", "resources");
  }

  private static Path pegs(String file) {
    return fixtures().resolve("scenarios/pegs-and-holes").resolve(file);
  }

  private static AddedFact fact(String predicate, String a, String b, Provenance p, boolean dynamic) {
    return new AddedFact(Atom.of(predicate, a, b), "uri:cril/action/" + predicate,
        List.of("uri:cril/demo2/" + a, "uri:cril/demo2/" + b), p, dynamic);
  }

  /** The paper's pegs and holes, resolved by hand: one fact from the rule, one from OWL, one dynamic. */
  private static Resolution pegs(boolean withOwnFacts) {
    Domain domain = PARSER.parseDomain(pegs("domain.pddls"), QUIET);
    Problem problem = PARSER.parseProblem(pegs("problem.pddls"), QUIET);
    List<AddedFact> added = List.of(
        fact("insertable", "CylindricalPillar_1", "CylindricalHole_4",
            new Provenance.Established("uri:cril/action/insertable", RULE, 1), false),
        fact("insertable", "TriangularPillar_2", "CylindricalHole_4", new Provenance.Inferred("OWL (HermiT)", 1), false),
        new AddedFact(Atom.of("available", "TriangularPillar_2"), "uri:cril/action/available",
            List.of("uri:cril/demo2/TriangularPillar_2"), new Provenance.Asserted(List.of("objects \"a\".ttl")), true),
        fact("insertable", "TriangularPillar_2", "TriangularPillar_2",
            new Provenance.Established("uri:cril/action/insertable", RULE, 2), false));
    List<InitElement> init = new ArrayList<>(withOwnFacts ? problem.init() : List.of());
    added.forEach(f -> init.add(f.atom()));
    return new Resolution(domain, problem.toBuilder().context(null).init(init).build(), added,
        List.of(new FilledType("CylindricalHole_4", "uri:cril/demo2/CylindricalHole_4", "hole",
            "uri:cril/shapes#Hole", new Provenance.Inferred("OWL (HermiT)", 0))),
        List.of(new Unification("predicate", "insertable", List.of("insertable", "fits"),
            List.of("uri:cril/action/insertable", "uri:b/fits"), "owl:equivalentProperty")),
        List.of());
  }

  private static Model parse(String jsonLd) {
    Model m = ModelFactory.createDefaultModel();
    RDFParser.fromString(jsonLd, Lang.JSONLD11).context(ContextResolver.create().jenaContext()).parse(m);
    return m;
  }

  @Test
  void jsonLdIsValidAndCarriesEveryProvenanceAndIri() {
    Model m = parse(ResolutionReport.of(pegs(true)).jsonLd());
    Resource resolution = m.listSubjectsWithProperty(m.createProperty(P, "addedFact")).next();
    assertTrue(resolution.hasProperty(org.apache.jena.vocabulary.RDF.type, m.createResource(P + "Resolution")));
    RDFList facts = resolution.getPropertyResourceValue(m.createProperty(P, "addedFact")).as(RDFList.class);
    assertEquals(4, facts.size());
    Resource first = facts.get(0).asResource();
    assertEquals("(insertable CylindricalPillar_1 CylindricalHole_4)",
        first.getProperty(m.createProperty(P, "fact")).getString());
    assertEquals("uri:cril/action/insertable",
        first.getPropertyResourceValue(m.createProperty(P, "predicate")).getURI());
    assertEquals(List.of("uri:cril/demo2/CylindricalPillar_1", "uri:cril/demo2/CylindricalHole_4"),
        first.getPropertyResourceValue(m.createProperty(P, "arguments")).as(RDFList.class)
            .asJavaList().stream().map(n -> n.asResource().getURI()).toList());
    Resource provenance = first.getPropertyResourceValue(m.createProperty(P, "provenance"));
    assertEquals(RULE, provenance.getProperty(m.createProperty(P, "establishedBy")).getString());
    assertEquals(1, provenance.getProperty(m.createProperty(P, "round")).getInt());
    assertTrue(m.contains(null, m.createProperty(P, "inferredBy"), "OWL (HermiT)"));
    assertTrue(m.contains(null, m.createProperty(P, "dynamic"), m.createTypedLiteral(true)));
    assertTrue(m.contains(null, m.createProperty(P, "typeIri"), m.createResource("uri:cril/shapes#Hole")));
    assertTrue(m.contains(null, m.createProperty(P, "unifiedAs"), "insertable"));
  }

  /** Titanium, pyld, rdflib and jsonld.js read one graph from resolution.jsonld (absent ones are skipped). */
  @Test
  void jsonLdIsReadAlikeByEveryProcessor(@TempDir Path dir) throws java.io.IOException {
    Map<Path, Model> expected = new LinkedHashMap<>();
    for (boolean own : List.of(true, false)) {
      Path file = dir.resolve("resolution-" + own + ".jsonld");
      Files.writeString(file, ResolutionReport.of(pegs(own)).jsonLd());
      expected.put(file, parse(Files.readString(file)));
    }
    GraphConformance.Result result = GraphConformance.check(expected, dir);
    System.out.println(result.summary(expected.size() + " resolution reports"));
    assertTrue(result.failures().isEmpty(), String.join("\n", result.failures()));
  }

  @Test
  void jsonLdIsDeterministic() {
    assertEquals(ResolutionReport.of(pegs(true)).jsonLd(), ResolutionReport.of(pegs(true)).jsonLd());
  }

  /** Every term of the report's vocabulary is declared in ontologies/pddls.ttl. */
  @Test
  void everyReportTermIsInTheVocabulary() {
    Graph onto = RDFDataMgr.loadGraph(fixtures().resolve("../../../ontologies/pddls.ttl").normalize().toString());
    Model report = parse(ResolutionReport.of(pegs(true)).jsonLd());
    List<String> used = new ArrayList<>();
    report.listStatements().forEach(s -> {
      used.add(s.getPredicate().getURI());
      if (s.getObject().isURIResource() && s.getObject().asResource().getURI().startsWith(P)) {
        used.add(s.getObject().asResource().getURI());
      }
    });
    used.stream().filter(u -> u.startsWith(P)).distinct().forEach(u ->
        assertTrue(onto.contains(NodeFactory.createURI(u), Node.ANY, Node.ANY), u + " is not in pddls.ttl"));
  }

  static Stream<Boolean> ownFacts() {
    return Stream.of(true, false);
  }

  @ParameterizedTest(name = "own init facts: {0}")
  @MethodSource("ownFacts")
  void commentedProblemParsesBackToTheResolvedProblem(boolean withOwnFacts) {
    Resolution r = pegs(withOwnFacts);
    String text = ResolvedProblemWriter.create().write(r);
    Problem back = PARSER.parseProblem(text, "resolved.pddl", QUIET);
    assertEquals(ResolvedProblemWriter.groupedProblem(r), back, text);
    assertEquals(new java.util.HashSet<>(r.problem().init()), new java.util.HashSet<>(back.init()), text);
    assertTrue(text.contains("\n    ; added by rule " + RULE + " (static: no action changes insertable)\n"
        + "    (insertable CylindricalPillar_1 CylindricalHole_4)\n"
        + "    (insertable TriangularPillar_2 TriangularPillar_2)\n"), text);
    assertTrue(text.contains("; inferred by OWL (HermiT) (static"), text);
    assertTrue(text.contains("; asserted in objects \"a\".ttl (dynamic: actions change available"), text);
    assertEquals(3, text.lines().filter(l -> l.strip().startsWith(";")).count(), text);
  }

  @Test
  void aRuleIdWithALineBreakStaysInItsComment() {
    Resolution base = pegs(true);
    AddedFact odd = fact("insertable", "CylindricalPillar_1", "TriangularPillar_2",
        new Provenance.Established("uri:x", "line one\n(insertable a b)", 1), false);
    List<InitElement> init = new ArrayList<>(base.problem().init());
    init.add(odd.atom());
    List<AddedFact> added = new ArrayList<>(base.addedFacts());
    added.add(odd);
    Resolution r = new Resolution(base.domain(), base.problem().toBuilder().init(init).build(), added,
        base.filledTypes(), base.unifications(), base.importedObjects());
    Problem back = PARSER.parseProblem(ResolvedProblemWriter.create().write(r), "r.pddl", QUIET);
    assertEquals(ResolvedProblemWriter.groupedProblem(r), back);
  }

  @Test
  void summaryCountsFactsByOrigin() {
    List<String> s = ResolutionReport.of(pegs(true)).summary();
    assertEquals("4 facts added", s.get(0));
    assertTrue(s.contains("  2 added by rule " + RULE + " (2 static, 0 dynamic)"), s::toString);
    assertTrue(s.contains("1 type filled"), s::toString);
    assertTrue(s.contains("  predicate insertable, fits -> insertable (owl:equivalentProperty)"), s::toString);
  }
}
