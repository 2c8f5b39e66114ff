package org.pddls.core.check;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.List;
import org.junit.jupiter.api.Test;
import org.junit.jupiter.params.ParameterizedTest;
import org.junit.jupiter.params.provider.CsvSource;
import org.pddls.core.diag.Diagnostic;
import org.pddls.core.diag.SemanticException;
import org.pddls.core.diag.Severity;
import org.pddls.core.model.Action;
import org.pddls.core.model.And;
import org.pddls.core.model.Atom;
import org.pddls.core.model.Domain;
import org.pddls.core.model.PredicateDeclaration;
import org.pddls.core.model.SourceSpan;
import org.pddls.core.model.TypedName;

/** What the checker accepts, and how it reports: every finding in one pass, bounded, with position. */
class ModelCheckerTest {

  @ParameterizedTest
  @CsvSource({
    "valid/rich-domain.pddl,",
    "valid/rich-problem.pddl, valid/rich-domain.pddl",
    "valid/untyped-domain.pddl,",
    "valid/untyped-problem.pddl, valid/untyped-domain.pddl",
    "base-domain.pddl,",
    "../write/roundtrip/every-construct-domain.pddls,",
    "../write/roundtrip/every-construct-problem.pddls, ../write/roundtrip/every-construct-domain.pddls"
  })
  void validInputChecksCleanEvenWhenStrict(String fixture, String domain) {
    Fixtures.Outcome outcome = Fixtures.check(fixture, domain, CheckSettings.STRICT);
    assertEquals(List.of(), outcome.diagnostics());
    assertFalse(outcome.rejected());
  }

  @Test
  void reportsEveryErrorOfThePassThenThrows() {
    Domain d =
        Domain.builder("d")
            .requirement(":strips")
            .predicate(new PredicateDeclaration("p", List.of(TypedName.of("?x", null)), SourceSpan.NONE))
            .structure(
                new Action(
                    "a",
                    List.of(TypedName.of("?x", null)),
                    new And(List.of(Atom.of("q", "?x"), Atom.of("p", "?x", "?x"), Atom.of("p", "?y")), SourceSpan.NONE),
                    Atom.of("p", "c"),
                    SourceSpan.NONE))
            .build();
    List<Diagnostic> seen = new ArrayList<>();
    SemanticException e =
        assertThrows(SemanticException.class, () -> ModelChecker.create(CheckSettings.LENIENT).check(d, seen::add));
    assertEquals(
        List.of("undeclared-predicate", "arity-mismatch", "undeclared-variable", "undeclared-constant"),
        seen.stream().map(Diagnostic::code).toList());
    assertEquals(4, e.errors().size());
    assertTrue(e.getMessage().contains("undeclared predicate q (declare it in :predicates)"), e.getMessage());
  }

  @Test
  void givesUpAfterMaxErrors() {
    Domain.Builder b = Domain.builder("d").requirement(":strips");
    for (int i = 0; i < 10; i++) {
      b.structure(new Action("a" + i, List.of(), Atom.of("undeclared" + i), null, SourceSpan.NONE));
    }
    List<Diagnostic> seen = new ArrayList<>();
    assertThrows(
        SemanticException.class,
        () -> ModelChecker.create(new CheckSettings(false, 3)).check(b.build(), seen::add));
    assertEquals(4, seen.size());
    assertEquals(Severity.FATAL, seen.get(3).severity());
  }

  @Test
  void namesCompareCaseInsensitivelyButKeepTheirSpelling() {
    Fixtures.Outcome outcome =
        Fixtures.check("negative/undeclared-predicate-effect.pddl", null, CheckSettings.LENIENT);
    assertTrue(outcome.diagnostics().get(0).message().contains("Holding"));
    assertTrue(
        Fixtures.check("valid/rich-problem.pddl", "valid/rich-domain.pddl", CheckSettings.STRICT)
            .diagnostics()
            .isEmpty());
  }

  @Test
  void missingRequirementIsReportedOncePerDocument() {
    Fixtures.Outcome outcome = Fixtures.check("valid/untyped-domain.pddl", null, CheckSettings.LENIENT);
    assertTrue(outcome.diagnostics().isEmpty());
    Domain d = (Domain) Fixtures.parse("valid/untyped-domain.pddl");
    Domain withoutEquality = d.toBuilder().requirements(List.of(":strips")).build();
    List<Diagnostic> seen = new ArrayList<>();
    ModelChecker.create(CheckSettings.LENIENT).check(withoutEquality, seen::add);
    assertEquals(1, seen.size(), seen.toString());
    assertEquals("missing-requirement", seen.get(0).code());
  }
}
