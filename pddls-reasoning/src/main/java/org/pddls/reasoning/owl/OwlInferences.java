package org.pddls.reasoning.owl;

import java.time.Duration;
import java.util.Collection;
import java.util.Map;
import org.apache.jena.graph.Graph;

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
   * property assertions between two of them, and the hierarchies. Not N² queries over the whole ABox: one
   * HermiT question per (individual, object property). The extra triples do not stay: the next call starts
   * from the knowledge base again (only the difference to the previous call is sent to HermiT).
   *
   * @throws InconsistentKnowledgeException if the extra facts contradict the knowledge
   * @throws ReasoningTimeoutException if it takes longer than the timeout
   */
  Graph infer(Graph extraAssertions, Collection<String> individualIris);

  /**
   * The function the OWL → CP → OWL pipeline plugs in: {@code data} is the knowledge as the pipeline sees it
   * (the knowledge base's triples may be in it or not; those are ignored), the result what OWL adds to it,
   * for every named individual of the knowledge base and of {@code data}.
   */
  Graph materialize(Graph data);

  /** How long the steps of {@code prepare} took: bridge, profile, load, consistency, classify, realize. */
  Map<String, Duration> timings();
}
