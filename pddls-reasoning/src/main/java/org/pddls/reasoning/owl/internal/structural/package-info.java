/**
 * The structural path of {@link org.pddls.reasoning.owl.OwlReasoner}: {@code OwlInferences} of knowledge in an
 * RDFS-like fragment computed as a closure over its Jena triples, with no OWL API and no HermiT class loaded.
 *
 * <ul>
 *   <li>{@code FragmentScan} decides membership triple by triple and reads the {@code Signature} (what each
 *       IRI is under the OWL API's lax RDF mapping: undeclared predicates are annotation properties), the
 *       axioms as {@code Rules} and the assertions; {@code BlankStructures} reads restrictions and chains;
 *   <li>{@code Closure} applies the rules to a {@code Facts} layer until nothing new follows, and stops at
 *       what it does not decide ({@code Beyond}: an inconsistency, an equality, a datatype question);
 *   <li>{@code Hierarchies} places each named class and object property by a hypothesis (a fresh instance);
 *   <li>{@code ClosureGraph} writes the inferred triples as HermiT's materialization does, {@code FactAnswer}
 *       answers one entailment question;
 *   <li>{@code StructuralInferences} ties them together and hands what the fragment does not decide (extra
 *       facts outside it, a closure beyond it, questions about built-in vocabulary) to HermiT, prepared on
 *       first such need.
 * </ul>
 *
 * <p>The equivalence with HermiT is tested, not assumed: {@code owl.structural.StructuralEquivalenceTest}
 * (every knowledge file of the repository and IBM's inputs), {@code GeneratedEquivalenceTest} (random knowledge
 * inside the fragment, with and without its axioms, knowledge and extra facts just outside it), {@code resolver.StructuralPathOutputTest}
 * (the resolver's files byte for byte) and {@code cli.StructuralPathClassLoadTest} (no OWL API or HermiT class
 * loaded). Widen the fragment only together with cases there that prove the wider one.
 */
package org.pddls.reasoning.owl.internal.structural;
