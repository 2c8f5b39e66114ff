/**
 * The structural path of {@link org.pddls.reasoning.owl.OwlReasoner}: {@code OwlInferences} of knowledge in an
 * RDFS-like fragment computed as a closure over its Jena triples, with no OWL API and no HermiT class loaded.
 *
 * <ul>
 *   <li>{@code FragmentScan} decides membership triple by triple and reads the {@code Signature} (what each
 *       IRI is under the OWL API's lax RDF mapping: undeclared predicates are annotation properties);
 *   <li>{@code ClassClosure} is the reflexive-transitive closure of the subclass edges (cycles are
 *       equivalences);
 *   <li>{@code ClosureGraph} writes the inferred triples as HermiT's materialization does, {@code FactAnswer}
 *       answers one entailment question;
 *   <li>{@code StructuralInferences} ties them together and hands what the fragment does not decide (extra
 *       facts outside it, questions about built-in vocabulary) to HermiT, prepared on first need.
 * </ul>
 *
 * <p>The equivalence with HermiT is tested, not assumed: {@code owl.structural.StructuralEquivalenceTest}
 * (every knowledge file of the repository and IBM's inputs), {@code GeneratedEquivalenceTest} (random knowledge
 * inside the fragment, knowledge and extra facts just outside it), {@code resolver.StructuralPathOutputTest}
 * (the resolver's files byte for byte) and {@code cli.StructuralPathClassLoadTest} (no OWL API or HermiT class
 * loaded). Widen the fragment only together with cases there that prove the wider one.
 */
package org.pddls.reasoning.owl.internal.structural;
