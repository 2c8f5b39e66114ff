package org.pddls.reasoning.cp;

import org.pddls.jena.rdf.PddlVocabulary;

/**
 * The IRIs conditional predicates are written with, in the {@code pddls:} and {@code pddl:} namespaces of
 * {@link PddlVocabulary} (documented in {@code ontologies/pddls.ttl}); the pair-node IRIs are IBM's
 * implementation's {@code pddl:parameters}, {@code pddl:param1}, {@code pddl:param2}, ... .
 */
public final class CpVocabulary {

  private static final String PDDLS = PddlVocabulary.PDDLS;
  private static final String PDDL = PddlVocabulary.PDDL;

  /** Links a predicate IRI to a rule: a SPARQL literal or a SHACL shape IRI. */
  public static final String ESTABLISHED_WITH = PDDLS + "establishedWith";

  /** The language tag of a SPARQL rule literal, as the paper and IBM's implementation write it: {@code "..."@sparql}. */
  public static final String SPARQL_LANGUAGE = "sparql";

  /** The datatype of a SPARQL rule literal, the typed alternative: {@code "..."^^pddls:sparql}. */
  public static final String SPARQL_DATATYPE = PDDLS + "sparql";

  /** The class of the reified argument tuple a pair shape validates (IBM's implementation's {@code sh:targetClass}). */
  public static final String PARAMETERS_CLASS = PDDL + "parameters";

  /** The argument properties of a reified tuple are this prefix followed by 1, 2, ... . */
  public static final String PARAM_PREFIX = PDDL + "param";

  private CpVocabulary() {}
}
