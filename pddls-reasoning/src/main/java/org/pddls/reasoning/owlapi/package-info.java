/**
 * PDDLS as an OWL API reasoner ({@link org.pddls.reasoning.owlapi.PddlsReasonerFactory}): HermiT's answers
 * over an ontology plus the facts its conditional predicates establish. Implementation in {@code .internal}.
 */
package org.pddls.reasoning.owlapi;
