package org.pddls.core.check.internal;

import java.util.ArrayList;
import java.util.HashMap;
import java.util.List;
import java.util.Map;
import org.pddls.core.diag.DiagnosticCollector;
import org.pddls.core.diag.StageClock;
import org.pddls.core.model.Action;
import org.pddls.core.model.Atom;
import org.pddls.core.model.Domain;
import org.pddls.core.model.DurativeAction;
import org.pddls.core.model.FluentAssignment;
import org.pddls.core.model.FunctionDeclaration;
import org.pddls.core.model.InitElement;
import org.pddls.core.model.Not;
import org.pddls.core.model.PddlNames;
import org.pddls.core.model.Problem;
import org.pddls.core.model.SourceSpan;
import org.pddls.core.model.TypedName;
import org.pddls.core.model.Structure;
import org.pddls.core.model.Term;
import org.pddls.core.model.TimedLiteral;
import org.pddls.core.model.TypeHierarchy;

/**
 * The checks of a problem against its domain. The domain itself is not checked again: its tables are
 * rebuilt silently and the problem's objects added to them.
 */
public final class ProblemChecker {

  private final Pass pass;
  private final StructureChecker checkers;

  private ProblemChecker(Pass pass) {
    this.pass = pass;
    this.checkers = new StructureChecker(pass);
  }

  public static void check(Problem problem, Domain domain, DiagnosticCollector collector, boolean strict) {
    Findings report = new Findings(collector, strict);
    DomainChecker.unknownRequirements(problem.requirements(), problem.span(), report);
    if (!problem.isFor(domain)) {
      report.error(
          problem.span(),
          "domain-mismatch",
          "problem " + problem.name() + " is for domain " + problem.domain() + ", not "
              + domain.name(),
          "check the problem's :domain or give it the domain " + problem.domain());
    }
    List<String> requirements = new ArrayList<>(domain.requirements());
    requirements.addAll(problem.requirements());
    TypeHierarchy types = TypeHierarchy.of(domain);
    Symbols symbols = DomainChecker.symbols(domain, types);
    // Each object and init element is a step: a problem of millions is checked only until the call's deadline.
    StageClock clock = StageClock.of("checking problem " + problem.name(), SourceSpan.at(problem.span().file(), 0, 0));
    for (TypedName o : problem.objects()) {
      clock.tick();
      symbols.addObject(o);
    }
    Pass pass = new Pass(report, new Requirements(requirements), types, symbols, true);
    new ProblemChecker(pass).run(problem, domain, clock);
  }

  private void run(Problem problem, Domain domain, StageClock clock) {
    Map<String, SourceSpan> constants = new HashMap<>();
    domain.constants().forEach(c -> constants.putIfAbsent(PddlNames.key(c.name()), c.span()));
    checkers.declarations().objects(problem.objects(), ":objects", constants, clock);
    for (InitElement e : problem.init()) {
      clock.tick();
      init(e);
    }
    if (problem.goal() != null) {
      checkers.formulas().check(problem.goal(), Scope.empty());
    }
    if (problem.constraints() != null) {
      pass.require(problem.constraints().span(), ":constraints", Requirements.CONSTRAINTS);
      checkers.formulas().check(problem.constraints(), Scope.empty());
    }
    if (problem.metric() != null) {
      domainPreferences(domain);
      checkers.terms().numeric(problem.metric().expression(), Scope.empty());
    }
  }

  private void init(InitElement e) {
    TermChecker terms = checkers.terms();
    if (e instanceof Atom a) {
      terms.atom(a, null);
    } else if (e instanceof Not n) {
      if (n.operand() instanceof Atom a) {
        terms.atom(a, null);
      } else {
        checkers.formulas().check(n.operand(), Scope.empty());
      }
    } else if (e instanceof FluentAssignment f) {
      terms.functionTerm(f.function(), null);
      FunctionDeclaration d = pass.symbols.function(f.function().function());
      if (d != null && !d.isNumeric() && f.value() instanceof Term t) {
        terms.objectTerm(t, null);
      } else if (d == null || d.isNumeric()) {
        terms.numeric(f.value(), null);
      }
    } else if (e instanceof TimedLiteral t) {
      pass.require(t.span(), "timed initial literal", Requirements.TIMED_INITIAL_LITERALS);
      init(t.literal());
    }
  }

  /** A metric may name preferences of the domain's actions and constraints. */
  private void domainPreferences(Domain domain) {
    if (domain.constraints() != null) {
      FormulaChecker.collectPreferences(domain.constraints(), pass.preferences);
    }
    for (Structure s : domain.structures()) {
      if (s instanceof Action a && a.precondition() != null) {
        FormulaChecker.collectPreferences(a.precondition(), pass.preferences);
      } else if (s instanceof DurativeAction d && d.condition() != null) {
        FormulaChecker.collectPreferences(d.condition(), pass.preferences);
      }
    }
  }
}
