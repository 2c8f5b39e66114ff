package org.pddls.bench;

import org.pddls.core.check.CheckSettings;
import org.pddls.core.check.ModelChecker;
import org.pddls.core.diag.ErrorHandler;
import org.pddls.core.model.Domain;
import org.pddls.core.model.Problem;
import org.pddls.core.parser.PddlParser;

/**
 * Our parser through its public API: both files parsed into the immutable model. With {@code check}, the
 * model checker's semantic pass (lenient) runs too, which is what PDDL4J's parse includes (declared objects,
 * types of init facts, ...), so that variant is the like-for-like one for semantic work.
 */
public final class PddlsContender implements ParserContender {

  private final PddlParser parser = PddlParser.create();
  private final ModelChecker checker;

  private PddlsContender(ModelChecker checker) {
    this.checker = checker;
  }

  public static PddlsContender parseOnly() {
    return new PddlsContender(null);
  }

  public static PddlsContender parseAndCheck() {
    return new PddlsContender(ModelChecker.create(CheckSettings.LENIENT));
  }

  @Override
  public String name() {
    return checker == null ? "pddls" : "pddls+check";
  }

  @Override
  public Object parse(BenchCase c) {
    Domain domain = parser.parseDomain(c.domain(), ErrorHandler.silent());
    Problem problem = parser.parseProblem(c.problem(), ErrorHandler.silent());
    if (checker != null) {
      checker.check(domain, ErrorHandler.silent());
      checker.check(problem, domain, ErrorHandler.silent());
    }
    return new Parsed(domain, problem);
  }

  @Override
  public long initAtoms(Object result) {
    return ((Parsed) result).problem().init().size();
  }

  private record Parsed(Domain domain, Problem problem) {}
}
