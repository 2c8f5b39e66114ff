package org.pddls.reasoning.cp;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.time.Duration;
import java.util.List;
import org.apache.jena.graph.Graph;
import org.apache.jena.graph.GraphUtil;
import org.apache.jena.graph.Triple;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;
import org.pddls.core.diag.Diagnostic;
import org.pddls.core.diag.ErrorHandler;

/** Refused and failing rules: one line per case (rule text, arity, expected code, expected message part). */
class RuleSafetyTest {

  private static final String EX = "PREFIX ex: <urn:ex:> ";
  private static final String DATA = """
      @prefix ex: <urn:ex:> .
      ex:a ex:near ex:b . ex:b ex:near ex:c . ex:c ex:near ex:a .
      ex:a ex:size 1 . ex:b ex:size 2 . ex:c ex:size "x" .
      """;

  private static Graph withRule(String query) {
    String escaped = query.replace("\\", "\\\\").replace("\"", "\\\"").replace("\n", "\\n");
    return TestKnowledge.turtle(DATA + "<urn:ex:p> <uri:pddls#establishedWith> \"" + escaped + "\"@sparql .");
  }

  private static CpException refused(String query, int arity, CpSettings settings) {
    Graph data = withRule(query);
    List<Triple> before = data.find().toList();
    CpException e = assertThrows(CpException.class, () -> ConditionalPredicates.create(settings)
        .evaluate(data, List.of(PredicateSignature.of("urn:ex:p", arity)), ErrorHandler.silent()));
    assertEquals(before.size(), data.size(), "the data graph is unchanged");
    return e;
  }

  @ParameterizedTest(name = "{2}: {0}")
  @CsvSource(delimiter = '|', textBlock = """
      INSERT DATA { <urn:ex:a> <urn:ex:p> <urn:ex:b> }                          | 2 | cp-update-refused  | SPARQL Update
      DELETE WHERE { ?s ?p ?o }                                                  | 2 | cp-update-refused  | nothing was changed
      DESCRIBE <urn:ex:a>                                                        | 2 | cp-form-refused    | DESCRIBE
      SELECT ?x ?y WHERE { SERVICE <http://example.org/sparql> { ?x ?q ?y } }    | 2 | cp-service-refused | SERVICE <http://example.org/sparql>
      SELECT ?x ?y WHERE { ?x ?q ?y FILTER EXISTS { SERVICE <urn:s> { ?x ?q ?y } } } | 2 | cp-service-refused | SERVICE
      SELECT ?x ?y WHERE { ?x ?q ?y FILTER (<http://jena.apache.org/ARQ/jsFunction#f>(?x)) } | 2 | cp-script-refused | script function
      SELECT ?x ?y WHERE { ?x ?q ?y FILTER (<java:org.apache.jena.sparql.function.library.sha1sum>(?x)) } | 2 | cp-java-refused | <java:org.apache.jena.sparql.function.library.sha1sum>
      PREFIX j: <java:org.apache.jena.sparql.function.library.> SELECT ?x ?y WHERE { ?x ?q ?y BIND (j:sha1sum(?x) AS ?h) } | 2 | cp-java-refused | java: extension functions
      SELECT ?x ?y WHERE { ?x <java:org.apache.jena.sparql.pfunction.library.listMember> ?y } | 2 | cp-java-refused | listMember
      SELECT ?x ?y WHERE { ?x <java:org.apache.jena.sparql.pfunction.library.listMember>/<urn:ex:near> ?y } | 2 | cp-java-refused | listMember
      SELECT ?x ?y WHERE { ?x ?q ?y FILTER NOT EXISTS { ?x <java:Evil> ?y } } | 2 | cp-java-refused | java:Evil
      SELECT ?x ?y WHERE { ?x ?q ?y } ORDER BY (<java:org.apache.jena.sparql.function.library.sha1sum>(STR(?x))) | 2 | cp-java-refused | sha1sum
      SELECT ?x ?y WHERE { ?x ?q ?y } GROUP BY ?x ?y ORDER BY (<java:Evil>(?x)) | 2 | cp-java-refused | java:Evil
      SELECT ?x ?y WHERE { { SELECT ?x ?y WHERE { ?x ?q ?y } ORDER BY (<java:Evil>(?y)) LIMIT 9 } } | 2 | cp-java-refused | java:Evil
      SELECT ?x ?y WHERE { ?x ?q ?y } GROUP BY ?x ?y HAVING (COUNT(<java:Evil>(?x)) > 0) | 2 | cp-java-refused | java:Evil
      SELECT ?x ?y WHERE { ?x ?q ?y } GROUP BY (<java:Evil>(?x) AS ?g) ?x ?y | 2 | cp-java-refused | java:Evil
      SELECT ?x ?y WHERE { ?x ?q ?y } ORDER BY (EXISTS { ?x <java:Evil> ?y }) | 2 | cp-java-refused | java:Evil
      SELECT ?x ?y WHERE { ?x ?q ?y } ORDER BY (<http://jena.apache.org/ARQ/jsFunction#f>(?x)) | 2 | cp-script-refused | script function
      SELECT ?x ?y WHERE { ?x ^<JAVA:Evil>/<urn:ex:near> ?y } | 2 | cp-java-refused | JAVA:Evil
      SELECT ?x ?y WHERE { ?x ?q ?y                                              | 2 | cp-sparql-syntax   | line 1, column
      SELECT ?x WHERE { ?x ?q ?y }                                               | 2 | cp-arity           | SELECT of 1 variable, but the predicate has 2 arguments
      SELECT * WHERE { ?x ?q ?y }                                                | 2 | cp-arity           | SELECT *
      ASK { ?x ?q ?y }                                                           | 2 | cp-arity           | ASK query (0-ary)
      CONSTRUCT { ?x <urn:ex:p> ?y } WHERE { ?x ?q ?y }                           | 3 | cp-arity           | CONSTRUCT query (binary)
      SELECT ?x ?y WHERE { ?x ?q ?y }                                            | 2 | cp-result-cap      | more than 3 results
      """)
  void refusesWithAClearError(String query, int arity, String code, String message) {
    CpException e = refused(query, arity, CpSettings.builder().maxResults(3).build());
    Diagnostic d = e.errors().get(0);
    assertEquals(code, d.code(), d::format);
    assertTrue(d.message().contains(message), d::format);
    assertTrue(d.message().contains("<urn:ex:p>"), "names the predicate: " + d.format());
  }

  /** TopBraid runs a shape's SPARQL itself: a java: IRI anywhere in the shape refuses the rule before. */
  @ParameterizedTest(name = "SHACL: {0}")
  @CsvSource(delimiter = '|', textBlock = """
      sh:construct "CONSTRUCT { $this ex:p ?x } WHERE { $this ex:near ?x FILTER (<java:org.apache.jena.sparql.function.library.sha1sum>(?x) != '') }"
      sh:prefixes ex:javaPrefixes ; sh:construct "CONSTRUCT { $this ex:p ?x } WHERE { $this ex:near ?x BIND (j:sha1sum(?x) AS ?h) }"
      sh:construct "CONSTRUCT { $this ex:p ?x } WHERE { $this ex:near ?x FILTER (<\\\\u006Aava:org.apache.jena.sparql.function.library.sha1sum>(?x) != '') }"
      sh:construct "CONSTRUCT { $this ex:p ?x } WHERE { $this ex:near ?x } ORDER BY (<\\\\U0000006Aava:Evil>(?x))"
      sh:construct "PREFIX j: <j\\\\u0061va:org.apache.jena.sparql.function.library.> CONSTRUCT { $this ex:p ?x } WHERE { $this ex:near ?x BIND (j:sha1sum(?x) AS ?h) }"
      """)
  void shaclSparqlRefusesJavaFunctions(String rule) {
    Graph data = TestKnowledge.turtle("""
        @prefix sh: <http://www.w3.org/ns/shacl#> .
        @prefix xsd: <http://www.w3.org/2001/XMLSchema#> .
        @prefix ex: <urn:ex:> .
        ex:a a ex:Thing ; ex:near ex:b .
        ex:p <uri:pddls#establishedWith> ex:Shape .
        ex:javaPrefixes sh:declare [ sh:prefix "j" ;
            sh:namespace "java:org.apache.jena.sparql.function.library."^^xsd:anyURI ] .
        ex:Shape a sh:NodeShape ; sh:targetClass ex:Thing ; sh:rule [ a sh:SPARQLRule ; RULE ] .
        """.replace("RULE", rule));
    CpException e = assertThrows(CpException.class, () -> ConditionalPredicates.create()
        .evaluate(data, List.of(PredicateSignature.of("urn:ex:p", 2)), ErrorHandler.silent()));
    assertEquals("cp-java-refused", e.errors().get(0).code(), e::getMessage);
  }

  @Test
  void aRuleRefusedOnceIsRefusedAgainOnEveryEvaluation() {
    // Rules' parsed queries are remembered between evaluations: the refusal must be reported every time.
    for (int i = 0; i < 2; i++) {
      assertEquals("cp-service-refused", refused("SELECT ?x ?y WHERE { SERVICE <urn:s> { ?x ?q ?y } }", 2,
          CpSettings.DEFAULT).errors().get(0).code(), "evaluation " + i);
    }
  }

  @Test
  void aDistinctRuleGivesTheSameFactsOnEveryEvaluation() {
    Graph data = withRule(EX + "SELECT DISTINCT ?x ?y WHERE { ?x ex:near ?y . ?y ex:near ?z }");
    List<PredicateSignature> p = List.of(PredicateSignature.of("urn:ex:p", 2));
    CpResult first = ConditionalPredicates.create().evaluate(data, p, ErrorHandler.silent());
    assertEquals(3, first.facts().size(), first.facts()::toString);
    assertEquals(first.facts(), ConditionalPredicates.create().evaluate(data, p, ErrorHandler.silent()).facts());
  }

  @Test
  void syntaxErrorNamesLineAndColumnOfTheQuery() {
    CpException e = refused(EX + "\nSELECT ?x ?y\nWHERE { ?x ex:near ?y . FILTER (?x = ) }", 2, CpSettings.DEFAULT);
    assertTrue(e.getMessage().contains("line 3, column 38"), e.getMessage());
  }

  @Test
  void timeoutIsAnErrorNamingTheRule() {
    // A cross product of every triple six times over (200^6 rows): far beyond the timeout on any machine.
    String slow = "SELECT ?a ?f WHERE { ?a ?p ?b . ?c ?q ?d . ?e ?r ?f . ?g ?s ?h . ?i ?t ?j . ?k ?u ?l }";
    Graph data = withRule(slow);
    for (int i = 0; i < 200; i++) {
      GraphUtil.add(data, List.of(Triple.create(TestKnowledge.iri("urn:ex:n" + i),
          TestKnowledge.iri("urn:ex:near"), TestKnowledge.iri("urn:ex:m" + i))).iterator());
    }
    CpSettings settings = CpSettings.builder().timeout(Duration.ofMillis(200)).build();
    CpException e = assertThrows(CpException.class, () -> ConditionalPredicates.create(settings)
        .evaluate(data, List.of(PredicateSignature.of("urn:ex:p", 2)), ErrorHandler.silent()));
    assertEquals("cp-timeout", e.errors().get(0).code(), e::getMessage);
  }

  @Test
  void everyRuleIsTriedBeforeThrowing() {
    Graph data = TestKnowledge.turtle(DATA + """
        <urn:ex:p> <uri:pddls#establishedWith> "SELECT ?x WHERE {"@sparql , "DESCRIBE ?x WHERE { ?x ?p ?o }"@sparql .
        """);
    CpException e = assertThrows(CpException.class,
        () -> ConditionalPredicates.create().evaluate(data, List.of(), ErrorHandler.silent()));
    assertEquals(List.of("cp-form-refused", "cp-sparql-syntax"),
        e.errors().stream().map(Diagnostic::code).sorted().toList());
  }

  @Test
  void nonIriResultsAreSkippedWithOneWarning() {
    Graph data = withRule(EX + "SELECT ?x ?s WHERE { ?x ex:size ?s }");
    CpResult r = ConditionalPredicates.create()
        .evaluate(data, List.of(PredicateSignature.of("urn:ex:p", 2)), ErrorHandler.silent());
    assertEquals(List.of(), r.facts());
    assertEquals(List.of("cp-non-iri-argument"), r.warnings().stream().map(Diagnostic::code).toList());
  }

  /** A query nested deeper than the limit is refused with its position, before ARQ's recursive parser. */
  @org.junit.jupiter.api.Test
  void deeplyNestedQueriesAreRefusedWithTheirPosition() {
    for (String query : List.of(
        "SELECT ?x ?y WHERE { ?x ?q ?y FILTER (" + "(".repeat(50_000) + "true" + ")".repeat(50_000) + ") }",
        "SELECT ?x ?y WHERE { " + "{ ".repeat(50_000) + "?x ?q ?y" + " }".repeat(50_000) + " }")) {
      CpException e = refused(query, 2, CpSettings.builder().build());
      Diagnostic d = e.errors().get(0);
      assertEquals("cp-sparql-syntax", d.code(), d::format);
      assertTrue(d.message().contains("deeper than 1000 levels at line 1, column"), d::format);
    }
  }
}
