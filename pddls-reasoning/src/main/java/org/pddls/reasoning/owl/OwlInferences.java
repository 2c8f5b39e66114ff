package org.pddls.reasoning.owl;

import java.time.Duration;
import java.util.Collection;
import java.util.Map;
import org.apache.jena.graph.Graph;
import org.apache.jena.graph.Triple;

/**
 * A knowledge base classified and realized by HermiT, kept warm for repeated questions (a control loop that
 * re-resolves as the scene changes). Every graph returned holds <b>inferred triples only</b>: nothing that
 * the knowledge base or the caller's graph asserts. Thread-safe (calls are serialized); every call is
 * bounded by {@link ReasonerSettings#timeout()}.
 */
public interface OwlInferences {

  /**
   * What the knowledge base alone entails, for all its named individuals: their inferred {@code rdf:type},
   * {@code owl:sameAs} and object property assertions among them, plus the class and property hierarchies
   * ({@code rdfs:subClassOf}, {@code owl:equivalentClass}, {@code rdfs:subPropertyOf}, {@code
   * owl:equivalentProperty}) as {@link ReasonerSettings} asks. Computed once, then cached.
   */
  Graph inferred();

  /**
   * What the knowledge base plus {@code extraAssertions} (a problem's facts: ABox triples in the knowledge
   * base's vocabulary) entails about the named {@code individualIris}: their types and sameAs, object
   * property assertions between two of them, and the hierarchies. The property assertions are decided pair by
   * pair, never by enumerating a property over the whole ABox, unless the individuals are (nearly) all of the
   * knowledge or too many (see the package documentation and {@link ReasonerSettings#maxPairQuestions()}).
   * The extra triples do not stay: the next call starts from the knowledge base again (only the difference to
   * the previous call is sent to HermiT).
   *
   * @throws InconsistentKnowledgeException if the extra facts contradict the knowledge
   * @throws ReasoningTimeoutException if it takes longer than the timeout
   */
  default Graph infer(Graph extraAssertions, Collection<String> individualIris) {
    return infer(extraAssertions, individualIris, null);
  }

  /**
   * Like {@link #infer(Graph, Collection)}, with object property assertions only for {@code propertyIris}
   * (e.g. the IRIs of a domain's binary predicates); null: every object property of the ontology. Types,
   * sameAs and the hierarchies are not restricted.
   */
  Graph infer(Graph extraAssertions, Collection<String> individualIris, Collection<String> propertyIris);

  /**
   * The function the OWL → CP → OWL pipeline plugs in: {@code data} is the knowledge as the pipeline sees it
   * (the knowledge base's triples may be in it or not; those are ignored), the result what OWL adds to it,
   * for every named individual of the knowledge base and of {@code data}.
   */
  Graph materialize(Graph data);

  /**
   * {@link #materialize(Graph)} restricted like {@link #infer(Graph, Collection, Collection)}: inferences
   * about {@code individualIris} only (null: every named individual) and object property assertions of
   * {@code propertyIris} only (null: every object property).
   */
  Graph materialize(Graph data, Collection<String> individualIris, Collection<String> propertyIris);

  /**
   * Whether {@code facts} (all in {@code data}) are inert: assertions {@code a p b} between individuals that
   * the knowledge base or {@code data} knows, for properties {@code p} outside the built-in vocabularies that
   * no logical axiom of the knowledge base and no other triple of {@code data} mentions. Such a fact entails
   * only itself (and {@code owl:topObjectProperty(a, b)}, true anyway) and cannot make the knowledge
   * inconsistent, so any materialization of {@code data} adds to it what the same materialization of {@code
   * data} without the facts adds. True lets OWL → CP → OWL skip an OWL step after rules that established
   * only such facts. False when not known (the default).
   */
  default boolean inert(Graph data, Collection<Triple> facts) {
    return false;
  }

  /**
   * Whether the knowledge base plus {@code extraAssertions} entails {@code fact}, its negation, or neither.
   * {@code fact} is {@code a rdf:type C} (negation: {@code ClassAssertion(ObjectComplementOf(C), a)}) or
   * {@code a p b} for an object property {@code p} (negation: {@code NegativeObjectPropertyAssertion(p, a,
   * b)}); a {@code p} the ontology declares as something else than an object property is never entailed.
   * Like {@link #infer}, the extra triples do not stay.
   *
   * @throws InconsistentKnowledgeException if the extra facts contradict the knowledge
   * @throws ReasoningTimeoutException if it takes longer than the timeout
   * @throws IllegalArgumentException if a node of {@code fact} is not an IRI
   */
  Entailment entailment(Graph extraAssertions, Triple fact);

  /** How long the steps of {@code prepare} took: bridge, profile, load, consistency, classify, realize. */
  Map<String, Duration> timings();
}
