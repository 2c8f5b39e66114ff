package org.pddls.core.check;

import java.net.URISyntaxException;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import org.pddls.core.diag.Diagnostic;
import org.pddls.core.diag.ErrorHandler;
import org.pddls.core.diag.InputException;
import org.pddls.core.model.Domain;
import org.pddls.core.model.PddlDocument;
import org.pddls.core.model.Problem;
import org.pddls.core.parser.PddlParser;

/** Parses the checker's fixture files and runs the checker, collecting what it reports. */
final class Fixtures {

  private static final PddlParser PARSER = PddlParser.create();

  private Fixtures() {}

  static Path dir() {
    try {
      return Path.of(Fixtures.class.getResource("/check").toURI());
    } catch (URISyntaxException e) {
      throw new IllegalStateException(e);
    }
  }

  static PddlDocument parse(String relative) {
    return PARSER.parse(dir().resolve(relative), ErrorHandler.silent());
  }

  /** What one check run reported, and whether it ended in a semantic exception. */
  record Outcome(List<Diagnostic> diagnostics, boolean rejected) {}

  /** Checks a domain fixture, or a problem fixture against {@code domain} (null for a domain fixture). */
  static Outcome check(String fixture, String domain, CheckSettings settings) {
    PddlDocument document = parse(fixture);
    List<Diagnostic> seen = new ArrayList<>();
    ModelChecker checker = ModelChecker.create(settings);
    try {
      if (domain == null) {
        checker.check((Domain) document, seen::add);
      } else {
        checker.check((Problem) document, (Domain) parse(domain), seen::add);
      }
      return new Outcome(seen, false);
    } catch (InputException e) {
      return new Outcome(seen, true);
    }
  }
}
