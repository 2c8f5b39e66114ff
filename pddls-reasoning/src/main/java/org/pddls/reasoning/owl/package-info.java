/**
 * OWL 2 reasoning with HermiT 1.4.5.519 through the OWL API 5.5.1, and without them where the knowledge allows.
 *
 * <pre>{@code
 * OwlInferences owl = OwlReasoner.create(ReasonerSettings.DEFAULT).prepare(kb, handler);
 * Graph inferred = owl.inferred();                               // the knowledge base alone
 * Graph forProblem = owl.infer(problemFacts, List.of(bookIri, boxIri));  // plus a problem's facts
 * Function<Graph, Graph> step = owl::materialize;                // for the OWL -> CP -> OWL pipeline
 * }</pre>
 *
 * <p><b>Two paths.</b> Knowledge in the structural fragment is answered by a closure that equals what HermiT
 * entails, without loading the OWL API or HermiT. The fragment: declarations; class and property assertions of
 * declared properties; annotations (any undeclared predicate, which the OWL API's lax mapping reads as an
 * annotation property, so IBM's demo2 with its section shapes, sizes, rules and SHACL shape) and RDF lists of
 * blank nodes; {@code rdfs:subClassOf}, {@code owl:equivalentClass} and {@code owl:disjointWith} between named
 * classes, and a named class below or equivalent to an {@code owl:hasValue} or {@code owl:hasSelf}
 * restriction; sub-, equivalent and inverse properties, domains, ranges (classes and common datatypes),
 * functional, symmetric and transitive properties, property chains (through {@code owl:topObjectProperty}
 * too), within OWL 2 DL's restrictions; literals of {@code xsd:string}, language-tagged strings, {@code
 * xsd:integer}, {@code xsd:decimal}, {@code xsd:double}, {@code xsd:boolean} and {@code xsd:anyURI} in their
 * lexical spaces. These axioms are Horn rules over the named individuals; their least model, computed once
 * for the knowledge and as a layer over it for each call's facts, is what HermiT entails as long as it breaks
 * no constraint and equates no two individuals. Anything else — other class expressions, {@code owl:sameAs},
 * other datatypes, ill-typed literals, a class that is also a property, knowledge or a call whose closure
 * meets an inconsistency or an equality — goes to HermiT (prepared on the call that needs it). The paper's
 * pegs and holes and stacking knowledge and IBM's demo2 are in the fragment. {@link
 * org.pddls.reasoning.owl.ReasonerSettings#structural()} false always runs HermiT; {@link
 * org.pddls.reasoning.owl.OwlInferences#timings()} has the key {@code structural} on the structural path,
 * HermiT's steps otherwise, and the debug log says which path ran and why.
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
 * <p><b>Object property assertions among a few individuals.</b> For the individuals S asked for (and the
 * properties asked for: {@code infer(extra, individuals, propertyIris)}, null meaning all), each object
 * property is materialized by one of two strategies:
 * <ul>
 *   <li><i>pairwise</i>, when |S|² ≤ {@link org.pddls.reasoning.owl.ReasonerSettings#maxPairQuestions()}
 *       (default 10,000) and S is less than {@link org.pddls.reasoning.owl.ReasonerSettings#enumerationShare()}
 *       (default 90 %) of the knowledge's named individuals: every candidate pair (a, b) ∈ S × S is one
 *       question {@code isEntailed(ClassAssertion(ObjectSomeValuesFrom(p, ObjectOneOf(b)), a))}, one
 *       HermiT tableau test over the ABox. Cost: |S|² × |properties| tests, each about one consistency check,
 *       independent of how many instances p has elsewhere. (Asked as {@code ObjectPropertyAssertion(p, a, b)}
 *       HermiT goes through its property instance manager, whose first use computes the known and possible
 *       instances of every property over the whole ABox: measured, no cheaper than enumeration.) The OWL API
 *       batches only "all of these axioms" ({@code isEntailed(Set)}), which cannot decide pairs one by one.
 *       Candidates are pruned by necessary conditions only: a property no logical axiom mentions is skipped;
 *       pairs already asserted are not asked; a named class asserted as domain (range) of p or of a
 *       super-property must be among a's (b's) inferred types.
 *   <li><i>enumeration</i> otherwise (and for {@code inferred()} and {@code materialize(data)}, which ask for
 *       every individual): {@code getObjectPropertyValues(a, p)} per a ∈ S, for which HermiT computes every
 *       instance of p in the ABox once — n² for a property like the stacking example's top chain — and then
 *       answers from that cache. Cheaper per pair when S is most of the ABox, ruinous for a few individuals.
 * </ul>
 * Both give the same triples (tested). Figures: pddls-reasoning/README.md.
 *
 * <p>{@code materialize(data)} is the pipeline's {@code Graph -> inferred Graph}: give it everything the
 * pipeline knows (asserted + established, with or without the knowledge base's own triples); it returns what
 * OWL adds, for every named individual. Errors: {@link
 * org.pddls.reasoning.owl.InconsistentKnowledgeException} (with a justification), {@link
 * org.pddls.reasoning.owl.ReasoningTimeoutException}; both are input errors (CLI exit 2).
 */
package org.pddls.reasoning.owl;
