/**
 * OWL 2 reasoning with HermiT 1.4.5.519 through the OWL API 5.5.1.
 *
 * <pre>{@code
 * OwlInferences owl = OwlReasoner.create(ReasonerSettings.DEFAULT).prepare(kb, handler);
 * Graph inferred = owl.inferred();                               // the knowledge base alone
 * Graph forProblem = owl.infer(problemFacts, List.of(bookIri, boxIri));  // plus a problem's facts
 * Function<Graph, Graph> step = owl::materialize;                // for the OWL -> CP -> OWL pipeline
 * }</pre>
 *
 * <p>The knowledge base is bridged to the OWL API once (its triples as N-Triples through the OWL API's RDF
 * mapping), HermiT classifies and realizes it once, and the reasoner stays warm: {@link
 * org.pddls.reasoning.owl.OwlInferences#infer} and {@link org.pddls.reasoning.owl.OwlInferences#materialize}
 * add the caller's facts to that ontology, flush HermiT and ask it — only the difference to the previous
 * call is applied. Every result holds inferred triples only: {@code rdf:type}, {@code owl:sameAs}, object
 * property assertions among the individuals asked for, {@code rdfs:subClassOf}/{@code owl:equivalentClass}
 * between named classes, {@code rdfs:subPropertyOf}/{@code owl:equivalentProperty} between named object
 * properties. Data property values are not materialized.
 *
 * <p>{@code materialize(data)} is the pipeline's {@code Graph -> inferred Graph}: give it everything the
 * pipeline knows (asserted + established, with or without the knowledge base's own triples); it returns what
 * OWL adds, for every named individual. Errors: {@link
 * org.pddls.reasoning.owl.InconsistentKnowledgeException} (with a justification), {@link
 * org.pddls.reasoning.owl.ReasoningTimeoutException}; both are input errors (CLI exit 2).
 */
package org.pddls.reasoning.owl;
