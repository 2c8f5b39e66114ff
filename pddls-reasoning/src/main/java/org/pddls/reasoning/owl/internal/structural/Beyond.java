package org.pddls.reasoning.owl.internal.structural;

/**
 * The closure met what it does not decide: an inconsistency (a disjointness violated, an unsatisfiable
 * class), an equality (two values of a functional property) or a data value of another datatype than its
 * range (whether its value lies in the range is datatype reasoning). HermiT answers then, with its own
 * diagnostics; {@link #inconsistent} tells a question's hypothesis that it is contradicted.
 */
final class Beyond extends RuntimeException {

  private static final long serialVersionUID = 1L;

  final boolean inconsistent;

  private Beyond(String why, boolean inconsistent) {
    super(why, null, false, false);
    this.inconsistent = inconsistent;
  }

  static Beyond inconsistency(String why) {
    return new Beyond(why, true);
  }

  static Beyond undecided(String why) {
    return new Beyond(why, false);
  }
}
