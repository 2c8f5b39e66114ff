package org.pddls.cli;

import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import org.pddls.core.check.CheckSettings;
import org.pddls.core.check.ModelChecker;
import org.pddls.core.diag.Diagnostic;
import org.pddls.core.diag.InputException;
import org.pddls.core.model.Domain;
import org.pddls.core.model.PddlDocument;
import org.pddls.core.model.PddlNames;
import org.pddls.core.model.Problem;
import org.pddls.core.model.SourceSpan;
import org.pddls.core.parser.ParserSettings;
import org.pddls.jena.context.ContextResolver;
import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;

/**
 * {@code pddls check FILE...}: parses every file, checks every domain, and every problem against the given
 * domain its {@code :domain} names; reports every finding of every file in one run.
 */
@Command(
    name = "check",
    mixinStandardHelpOptions = true,
    description = {
      "Parse and check PDDL / PDDLS domains and problems (in any order).",
      "Each problem is checked against the domain among FILE that its (:domain ...) names;"
          + " without it, the problem is only parsed, with a warning.",
      "Each :context is given its JSON-LD 1.1 meaning: undefined prefixes, invalid IRIs, conflicting"
          + " terms and unloadable context references are errors.",
      "Diagnostics go to stderr as FILE:LINE:COL: error: MESSAGE (hint) [code].",
      "Exit status: 0 all files parse and check, 2 any error, 1 internal error."
    },
    footerHeading = "%nExample:%n",
    footer = {
      "  pddls check domain.pddls problem.pddls",
      "  pddls check --strict ../shared/corpus/*/domain.pddl"
    })
final class CheckCommand extends CliCommand {

  @Parameters(arity = "1..*", paramLabel = "FILE", description = "Domain and problem files.")
  List<Path> files = new ArrayList<>();

  @Option(
      names = "--strict",
      description =
          "Reject the quirks of published benchmarks (= without :equality, sections out of order,"
              + " objects declared twice, ...) instead of warning about them.")
  boolean strict;

  @Mixin ContextOptions contextOptions = new ContextOptions();

  private record Parsed(Path file, PddlDocument document) {}

  @Override
  protected int run(Reporter reporter) {
    InputFiles input = new InputFiles(Formats.load(), parserSettings());
    ModelChecker checker = ModelChecker.create(strict ? CheckSettings.STRICT : CheckSettings.LENIENT);
    ContextResolver contexts = contextOptions.resolver();
    boolean failed = false;

    List<Parsed> parsed = new ArrayList<>();
    for (Path file : files) {
      try {
        parsed.add(new Parsed(file, input.read(file, reporter)));
      } catch (InputException e) {
        reporter.report(e);
        failed = true;
      }
    }

    Map<String, Domain> domains = domainsByName(parsed, reporter);
    for (Parsed p : parsed) {
      try {
        if (p.document() instanceof Domain d) {
          checker.check(d, reporter);
          if (d.context() != null) {
            contexts.resolve(d, reporter);
          }
        } else if (p.document() instanceof Problem problem) {
          checkProblem(problem, p.file(), domains, checker, reporter);
          checkProblemContext(problem, problem.domainAmong(domains.values()).orElse(null), contexts, reporter);
        }
      } catch (InputException e) {
        reporter.report(e);
        failed = true;
      }
    }

    err().printf(
        Locale.ROOT,
        "pddls check: %d file%s, %d error%s, %d warning%s%n",
        files.size(), plural(files.size()),
        reporter.errorCount(), plural(reporter.errorCount()),
        reporter.warningCount(), plural(reporter.warningCount()));
    return failed || reporter.hasErrors() ? ExitCodes.BAD_INPUT : ExitCodes.OK;
  }

  private ParserSettings parserSettings() {
    return ParserSettings.DEFAULT.toBuilder().strict(strict).build();
  }

  private static void checkProblem(
      Problem problem, Path file, Map<String, Domain> domains, ModelChecker checker, Reporter reporter) {
    Domain domain = problem.domainAmong(domains.values()).orElse(null);
    if (domain != null) {
      checker.check(problem, domain, reporter);
      return;
    }
    // The checker needs the domain (every predicate would be "undeclared" without it): parsing is all we can do.
    SourceSpan where =
        problem.span().isKnown() ? problem.span() : new SourceSpan(file.toString(), 0, 0, 0, 0);
    reporter.report(Diagnostic.warning(
        where,
        "domain-not-given",
        "domain '" + problem.domain() + "' of problem '" + problem.name()
            + "' is not among the files checked (or did not parse): domain-dependent checks skipped",
        "pass its domain file too"));
  }

  /** A problem's names see its domain's context too (the domain's own errors were reported with it). */
  private static void checkProblemContext(
      Problem problem, Domain domain, ContextResolver contexts, Reporter reporter) {
    if (problem.context() == null) {
      return;
    }
    contexts.resolve(problem, domain, reporter);
  }

  /** PDDL names are case-insensitive; the first domain of a name wins, a second one is worth a warning. */
  private static Map<String, Domain> domainsByName(List<Parsed> parsed, Reporter reporter) {
    Map<String, Domain> domains = new LinkedHashMap<>();
    for (Parsed p : parsed) {
      if (p.document() instanceof Domain d && domains.putIfAbsent(PddlNames.key(d.name()), d) != null) {
        reporter.warning(
            p.file().toString(),
            "duplicate-domain",
            "another file given earlier also defines domain '" + d.name() + "'",
            "problems naming it are checked against the first one");
      }
    }
    return domains;
  }

  private static String plural(int n) {
    return n == 1 ? "" : "s";
  }
}
