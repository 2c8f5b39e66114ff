package org.pddls.cli;

import java.io.IOException;
import java.io.OutputStreamWriter;
import java.io.Writer;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.time.Duration;
import org.pddls.core.diag.Deadline;
import org.pddls.core.write.PddlWriter;
import org.pddls.core.write.WriterSettings;
import org.pddls.resolver.Resolution;
import org.pddls.resolver.ResolutionReport;
import org.pddls.resolver.ResolvedProblemWriter;
import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Option;

/**
 * {@code pddls resolve --domain FILE... --problem FILE [--kb FILE]... [--out DIR]}: PDDLS domain(s) + problem
 * + knowledge to one plain PDDL domain and problem that any planner reads, and {@code resolution.jsonld}.
 */
@Command(
    name = "resolve",
    mixinStandardHelpOptions = true,
    description = {
      "Resolve a PDDLS problem against knowledge into plain PDDL any planner reads.",
      "The problem's objects and init facts are asserted into the knowledge; OWL (HermiT) -> conditional"
          + " predicates (SPARQL, SHACL) -> OWL (HermiT) runs; every entailed fact of a predicate bound to"
          + " an IRI is added to :init, grouped under a comment naming its origin; untyped objects get the"
          + " most specific bound type the knowledge entails.",
      "Names bound to one IRI, or to IRIs the knowledge proves equivalent, get one name; several domains"
          + " merge into one, named after the domain the problem's (:domain ...) names.",
      "PDDL is closed-world: a fact the knowledge does not entail is false for the planner; a fact whose"
          + " negation the knowledge entails is an error.",
      "With --out DIR: DIR/domain.pddl, DIR/problem.pddl, DIR/resolution.jsonld, all written or none;"
          + " without: the problem on stdout. A summary goes to stderr (not with --quiet).",
      "Exit status: 0 resolved, 2 bad input (unreadable or invalid file, conflicting domains, knowledge"
          + " contradicting the problem, inconsistent knowledge, reasoning timeout), 1 internal error."
    },
    footerHeading = "%nExample:%n",
    footer = {
      "  pddls resolve --domain domain.pddls --problem problem.pddls \\",
      "      --kb pegs-and-holes.ttl --kb pegs-and-holes-objects.ttl --out resolved/",
      "  pddls resolve --domain vendor-a-domain.pddls --domain vendor-b-domain.pddls \\",
      "      --problem problem.pddls --kb two-vendors-alignment.ttl",
      "  pddls resolve --repo skills/ --problem problem.pddls --out resolved/"
    })
final class ResolveCommand extends CliCommand {

  @Mixin ResolutionInputs inputs = new ResolutionInputs();

  @Mixin PlanQueryOptions planQuery = new PlanQueryOptions();

  @Option(names = "--out", paramLabel = "DIR",
      description = "Write domain.pddl, problem.pddl and resolution.jsonld into DIR (created if needed).")
  Path outDir;

  @Mixin ProgressOption progressOption = new ProgressOption();

  @Option(names = "--quiet", description = "No progress and no summary on stderr (diagnostics still).")
  boolean quiet;

  @Option(names = "--timeout", paramLabel = "SECONDS", defaultValue = "60", converter = Seconds.class,
      description = "The command's deadline: reading the knowledge, reasoning and every rule"
          + " (default: ${DEFAULT-VALUE}).")
  Duration timeout;

  @Override
  protected Duration deadlineOption() {
    return timeout;
  }

  @Override
  protected int run(Reporter reporter) {
    if (outDir != null) {
      output(null, null).checkTargets();
    }
    if (!planQuery.checkSources(inputs, reporter)) {
      return ExitCodes.BAD_INPUT;
    }
    Deadline deadline = deadline();
    Progress progress = progressOption.progress("pddls resolve", quiet, err());
    progress.step("reading " + (inputs.domainFiles.size() + 1) + " files");
    ResolutionInputs.ParsedFiles read = inputs.read(reporter);
    if (read == null) {
      return ExitCodes.BAD_INPUT;
    }
    int kbCount = inputs.kbFiles.size();
    progress.step("loading knowledge (" + kbCount + " file" + (kbCount == 1 ? "" : "s") + "), classifying and resolving");
    Resolution resolution = planQuery.given()
        ? resolution(planQuery.resolve(inputs, read, timeout, deadline, "--timeout", reporter))
        : inputs.resolve(read, timeout, deadline, "--timeout", reporter);
    if (resolution == null) {
      return ExitCodes.BAD_INPUT;
    }
    if (deadline.expired()) {
      reporter.error("--timeout", "reasoning-timeout", "pddls resolve did not finish within "
          + Seconds.describe(timeout) + ": nothing written",
          "raise --timeout (now " + Seconds.describe(timeout) + ") or simplify the knowledge");
      return ExitCodes.BAD_INPUT;
    }
    progress.step("writing");
    ResolutionReport report = ResolutionReport.of(resolution);
    if (outDir == null) {
      ResolvedProblemWriter.create().write(resolution, out());
    } else if (!writeAll(resolution, report, reporter)) {
      return ExitCodes.BAD_INPUT;
    }
    progress.done();
    if (!quiet) {
      // Counts on lines of their own, prefixed like every other line of the tool; details indented below.
      if (planQuery.summary() != null) {
        err().println("pddls resolve: " + planQuery.summary());
      }
      report.summary().forEach(line -> err().println(line.startsWith(" ") ? line : "pddls resolve: " + line));
    }
    return ExitCodes.OK;
  }

  private static Resolution resolution(org.pddls.repository.PlanQueryResult result) {
    return result == null ? null : result.resolution();
  }

  /** All three files or none: a failure to write is the user's to fix (a full disk, a read-only folder). */
  private boolean writeAll(Resolution resolution, ResolutionReport report, Reporter reporter) {
    try {
      output(resolution, report).commit();
      return true;
    } catch (org.pddls.core.diag.InputException e) {
      reporter.report(e);
      return false;
    }
  }

  /** The three files of --out DIR (their names alone when {@code resolution} is null, for checking). */
  private AtomicDirectory output(Resolution resolution, ResolutionReport report) {
    return new AtomicDirectory(outDir)
        .file("domain.pddl", out -> text(out, w -> PddlWriter.create(WriterSettings.PLAIN_PDDL)
            .write(resolution.domain(), w)))
        .file("problem.pddl", out -> text(out, w -> ResolvedProblemWriter.create().write(resolution, w)))
        .file("resolution.jsonld", out -> text(out, w -> w.write(planQuery.withSelection(report.jsonLd()))));
  }

  @FunctionalInterface
  private interface TextContent {
    void writeTo(Writer out) throws IOException;
  }

  private static void text(java.io.OutputStream out, TextContent content) throws IOException {
    Writer w = new OutputStreamWriter(out, StandardCharsets.UTF_8);
    content.writeTo(w);
    w.flush();
  }
}
