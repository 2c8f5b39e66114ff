package org.pddls.core.check.internal;

import java.util.HashMap;
import java.util.List;
import org.pddls.core.diag.DiagnosticCollector;
import org.pddls.core.model.DerivedStrata;
import org.pddls.core.model.Domain;
import org.pddls.core.model.SourceSpan;
import org.pddls.core.model.TypeHierarchy;

/** The checks of a domain, in the order of its sections. */
public final class DomainChecker {

  private DomainChecker() {}

  /** Reports every finding to {@code collector}; the caller throws at the end of the pass. */
  public static void check(Domain domain, DiagnosticCollector collector, boolean strict) {
    Findings report = new Findings(collector, strict);
    unknownRequirements(domain.requirements(), domain.span(), report);
    TypeHierarchy types = TypeHierarchy.of(domain);
    Pass pass =
        new Pass(report, new Requirements(domain.requirements()), types, symbols(domain, types), false);
    StructureChecker structures = new StructureChecker(pass);
    DeclarationChecker declarations = structures.declarations();
    declarations.types(domain.types());
    declarations.objects(domain.constants(), ":constants", new HashMap<>());
    declarations.predicates(domain.predicates());
    declarations.functions(domain.functions());
    if (domain.constraints() != null) {
      pass.require(domain.constraints().span(), ":constraints", Requirements.CONSTRAINTS);
      structures.formulas().check(domain.constraints(), Scope.empty());
    }
    structures.structures(domain.structures());
    stratification(domain, report);
  }

  /** PDDL 2.2 gives rules meaning only when no derived predicate depends on its own negation. */
  private static void stratification(Domain domain, Findings report) {
    DerivedStrata.of(domain).offender().ifPresent(rule -> report.error(
        rule.span(),
        "not-stratified",
        "the derived predicates are not stratified: " + rule.predicate() + " depends on its own negation"
            + " through this rule",
        "break the cycle of negations between derived predicates (a rule may negate only predicates"
            + " that do not depend on its own)"));
  }

  /** The symbol tables of a domain, without reporting anything (problems need them too). */
  static Symbols symbols(Domain domain, TypeHierarchy types) {
    Symbols symbols = new Symbols(types);
    domain.predicates().forEach(symbols::addPredicate);
    domain.functions().forEach(symbols::addFunction);
    domain.constants().forEach(symbols::addObject);
    return symbols;
  }

  static void unknownRequirements(List<String> requirements, SourceSpan span, Findings report) {
    for (String r : requirements) {
      if (!Requirements.isKnown(r)) {
        report.warning(
            span,
            "unknown-requirement",
            "unknown requirement " + r,
            "check its spelling; it is ignored");
      }
    }
  }
}
