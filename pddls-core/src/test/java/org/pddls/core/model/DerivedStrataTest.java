package org.pddls.core.model;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import org.junit.jupiter.api.Test;

class DerivedStrataTest {

  private static DerivedPredicate rule(String head, Formula body) {
    return new DerivedPredicate(head, List.of(), body, SourceSpan.NONE);
  }

  private static Formula not(Formula f) {
    return new Not(f, SourceSpan.NONE);
  }

  @Test
  void recursionStaysInItsStratumAndNegationClimbsOne() {
    DerivedStrata strata = DerivedStrata.of(List.of(
        rule("Reach", new Or(List.of(Atom.of("edge"), Atom.of("reach")), SourceSpan.NONE)),
        rule("isolated", not(Atom.of("reach"))),
        rule("calm", new Imply(Atom.of("isolated"), Atom.of("quiet"), SourceSpan.NONE)),
        rule("free", not(Atom.of("blocked")))));
    assertTrue(strata.isStratified());
    assertEquals(0, strata.stratum("reach"));
    assertEquals(0, strata.stratum("free"), "a negated predicate no rule derives does not climb");
    assertEquals(1, strata.stratum("isolated"));
    assertEquals(2, strata.stratum("calm"), "the antecedent of imply is negated");
    assertEquals(-1, strata.stratum("edge"));
    assertEquals(3, strata.strata().size());
    assertEquals(List.of("Reach", "free"), strata.strata().get(0).stream().map(DerivedPredicate::predicate).toList());
  }

  @Test
  void aPredicateDependingOnItsOwnNegationHasNoStrata() {
    DerivedStrata strata = DerivedStrata.of(List.of(
        rule("p", not(Atom.of("q"))),
        rule("q", new And(List.of(Atom.of("r"), not(Atom.of("p"))), SourceSpan.NONE))));
    assertFalse(strata.isStratified());
    assertTrue(strata.offender().isPresent());
    assertTrue(strata.strata().isEmpty());
  }
}
