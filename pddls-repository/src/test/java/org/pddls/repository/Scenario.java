package org.pddls.repository;

import java.nio.file.Path;
import java.util.List;
import org.pddls.core.diag.DiagnosticCollector;
import org.pddls.core.diag.ErrorHandler;
import org.pddls.core.model.Problem;
import org.pddls.core.parser.PddlParser;

/** The three-vendor cell of {@code src/test/resources/scenarios/skill-repository}, plus the painter. */
final class Scenario {

  static final Path FOLDER = Path.of(System.getProperty("pddls.fixtures", "../src/test/resources"))
      .resolve("scenarios/skill-repository");

  static final Path ARM = FOLDER.resolve("arm-domain.pddls");
  static final Path PEG_TOOL = FOLDER.resolve("peg-tool-domain.pddls");
  static final Path BASE = FOLDER.resolve("mobile-base-domain.pddls");
  static final Path PAINTER = FOLDER.resolve("painter-domain.pddls");
  static final Path ALIGNMENT = FOLDER.resolve("alignment.ttl");
  static final Path PROBLEM = FOLDER.resolve("problem.pddls");

  static List<Path> all() {
    return List.of(ARM, PEG_TOOL, BASE, PAINTER, ALIGNMENT);
  }

  static Problem problem() {
    return PddlParser.create().parseProblem(PROBLEM, new DiagnosticCollector(ErrorHandler.silent()));
  }

  private Scenario() {}
}
