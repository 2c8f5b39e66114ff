package org.pddls.cli;

import java.io.StringWriter;
import java.nio.charset.StandardCharsets;
import java.nio.file.Path;
import java.time.Duration;
import java.util.List;
import java.util.Locale;
import org.pddls.core.diag.Deadline;
import org.pddls.core.plan.Plan;
import org.pddls.core.plan.PlanText;
import org.pddls.jena.plan.LinkedPlan;
import org.pddls.jena.plan.PlanDocuments;
import org.pddls.jena.rdf.JsonLdContextForm;
import org.pddls.planner.Planner;
import org.pddls.planner.PlanningException;
import org.pddls.planner.PlanningResult;
import org.pddls.planner.UnsupportedFeatureException;
import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Option;

/**
 * {@code pddls plan}: resolve (as {@code pddls resolve}) and plan in one command, and print the plan with
 * the IRIs of its skills and objects. Plain PDDL with no knowledge is planned as it is.
 */
@Command(
    name = "plan",
    mixinStandardHelpOptions = true,
    description = {
      "Plan a PDDLS (or plain PDDL) problem: resolve it against knowledge as 'pddls resolve' does, then"
          + " hand the plain PDDL to a planner and print the plan.",
      "The embedded planner (default) needs nothing installed: lama-first's greedy search with h_FF and"
          + " landmark counts (--optimal: A* with an admissible heuristic); every plan it prints has been"
          + " validated against the domain. External planners: fast-downward, enhsp, or any command.",
      "Formats: text (IPC plan, one action per line, '; cost = N'), json and jsonld (each step's action"
          + " and arguments with their IRIs).",
      "Exit status: 0 plan found, 3 no plan exists or none was found within the limits (the reason on"
          + " stderr), 2 bad input, 1 internal error."
    },
    footerHeading = "%nExamples:%n",
    footer = {
      "  pddls plan --domain domain.pddls --problem problem.pddls --kb pegs-and-holes.ttl \\",
      "      --kb pegs-and-holes-objects.ttl --format jsonld",
      "  pddls plan --domain domain.pddl --problem p01.pddl --planner fast-downward --timeout 30",
      "  pddls plan --repo skills/ --problem problem.pddls --format jsonld",
      "  pddls plan --domain d.pddl --problem p.pddl --planner command \\",
      "      --planner-command 'my-planner {domain} {problem} {plan}'"
    })
final class PlanCommand extends CliCommand {

  @Mixin ResolutionInputs inputs = new ResolutionInputs();

  @Mixin JsonLdContextOption contextOption = new JsonLdContextOption();

  @Mixin PlanQueryOptions planQuery = new PlanQueryOptions();

  @Mixin PlannerOptions planner = new PlannerOptions();

  @Option(names = "--format", paramLabel = "FORMAT", defaultValue = "text",
      description = "text, json or jsonld (default: ${DEFAULT-VALUE}).")
  String format;

  @Option(names = "--out", paramLabel = "FILE",
      description = "Write the plan into FILE (completely or not at all) instead of stdout.")
  Path outFile;

  @Option(names = "--timeout", paramLabel = "SECONDS", defaultValue = "60", converter = Seconds.class,
      description = "The command's deadline: resolution and planning (default: ${DEFAULT-VALUE});"
          + " --search-timeout bounds the planner alone.")
  Duration timeout;

  @Override
  protected Duration deadlineOption() {
    return timeout;
  }

  /** The deadline of the resolution alone; {@code --timeout} says it for the whole command. */
  @Option(names = "--reasoning-timeout", paramLabel = "SECONDS", converter = Seconds.class, hidden = true,
      description = "Deprecated: use --timeout.")
  Duration reasoningTimeout;

  @Mixin ProgressOption progressOption = new ProgressOption();

  @Option(names = "--quiet", description = "No progress and no summary on stderr (diagnostics still).")
  boolean quiet;

  @Override
  protected int run(Reporter reporter) {
    String chosenFormat = format.toLowerCase(Locale.ROOT);
    if (!List.of("text", "json", "jsonld").contains(chosenFormat)) {
      reporter.error("--format", "bad-format", "unknown format '" + format + "'", "use text, json or jsonld");
      return ExitCodes.BAD_INPUT;
    }
    JsonLdContextForm contextForm = contextOption.form(chosenFormat.equals("jsonld"), reporter);
    if (contextForm == null) {
      return ExitCodes.BAD_INPUT;
    }
    if (!planQuery.checkSources(inputs, reporter)) {
      return ExitCodes.BAD_INPUT;
    }
    if (outFile != null) {
      AtomicOutput.checkTarget(outFile);
    }
    if (reasoningTimeout != null) {
      reporter.warning("--reasoning-timeout", "deprecated-option",
          "--reasoning-timeout is deprecated: --timeout is the deadline of the whole command",
          "use --timeout SECONDS (and --search-timeout SECONDS to bound the planner alone)");
    }
    Deadline deadline = deadline();
    Progress progress = progressOption.progress("pddls plan", quiet, err());
    PlannerOptions.Chosen choice = planner.planner(timeout, reporter);
    Planner chosen = choice == null ? null : choice.planner();
    progress.step("reading " + (inputs.domainFiles.size() + 1) + " files");
    ResolutionInputs.ParsedFiles read = inputs.read(reporter);
    if (chosen == null || read == null || reporter.hasErrors()) {
      return ExitCodes.BAD_INPUT;
    }
    progress.step(inputs.kbFiles.isEmpty() && inputs.domainFiles.size() == 1 ? "checking" : "resolving");
    boolean reasoningBound = reasoningTimeout != null && reasoningTimeout.compareTo(timeout) < 0;
    Duration reasoningLimit = reasoningBound ? reasoningTimeout : timeout;
    String limitOption = reasoningBound ? "--reasoning-timeout" : "--timeout";
    // The resolution ends by the command's deadline (the files read so far spent some of it), or sooner
    // with the deprecated --reasoning-timeout.
    Deadline resolutionDeadline = reasoningBound ? deadline.earlier(Deadline.after(reasoningTimeout)) : deadline;
    ResolutionInputs.PlainTask task = planQuery.given()
        ? planQuery.planned(inputs, read, reasoningLimit, resolutionDeadline, limitOption, reporter)
        : inputs.toPlainPddl(read, reasoningLimit, resolutionDeadline, limitOption, reporter);
    if (task == null) {
      return ExitCodes.BAD_INPUT;
    }
    progress.step("planning (" + chosen.name() + ")");
    // Each better plan of an anytime search, as it comes: the last one printed is the answer.
    int[] better = {0};
    planner.betterPlans = found -> {
      better[0]++;
      out().printf(Locale.ROOT, "; plan %d: %d step%s, cost %s%n", better[0], found.length(), found.length() == 1 ? "" : "s",
          PlanText.formatNumber(found.cost().orElse(found.length())));
      out().print(PlanText.write(found));
      out().flush();
    };
    // The planner gets what is left of the deadline (or --search-timeout, if shorter); when nothing is left,
    // its grounding says the time limit passed.
    choice = planner.planner(deadline.remaining(), reporter);
    if (choice == null) {
      return ExitCodes.BAD_INPUT;
    }
    chosen = choice.planner();
    long start = System.nanoTime();
    PlanningResult result;
    try {
      result = chosen.plan(task.domain(), task.problem());
    } catch (UnsupportedFeatureException e) {
      reporter.error(inputs.problemFile.toString(), "plan-unsupported", e.getMessage(),
          choice.provider().refusalHint(e));
      return ExitCodes.BAD_INPUT;
    } catch (PlanningException e) {
      reporter.error(inputs.problemFile.toString(), "planner-failed", e.getMessage(), "");
      return ExitCodes.INTERNAL_ERROR;
    }
    double seconds = (System.nanoTime() - start) / 1e9;
    if (result instanceof PlanningResult.NoPlan noPlan) {
      // The planner names the time it was given, what was left of the command's; say whose deadline it was.
      boolean commandDeadline = noPlan.reason() == PlanningResult.NoPlanReason.TIME_LIMIT && deadline.expired();
      err().println("pddls plan: no plan: " + noPlan.explanation()
          + (commandDeadline ? " (the command's --timeout of " + Seconds.describe(timeout) + " has passed)" : ""));
      noPlan.unreachableGoals().forEach(g -> err().println("  unreachable goal: " + g));
      return ExitCodes.NO_PLAN;
    }
    progress.done();
    Plan plan = ((PlanningResult.Solved) result).plan();
    LinkedPlan linked = LinkedPlan.of(plan, task.names());
    String rendered = render(linked, chosenFormat, contextForm, task, chosen.name());
    String text = chosenFormat.equals("text") ? rendered : planQuery.withSelection(rendered);
    if (outFile == null) {
      out().print(text);
    } else {
      AtomicOutput.write(outFile, o -> o.write(text.getBytes(StandardCharsets.UTF_8)), deadline, "--timeout",
          () -> err().println("pddls plan: waiting for a process to read the FIFO " + outFile + " (until --timeout)"));
    }
    if (!quiet) {
      err().printf(Locale.ROOT, "pddls plan: %d step%s, cost %s, by %s in %.2f s%n", plan.length(),
          plan.length() == 1 ? "" : "s", PlanText.formatNumber(plan.cost().orElse(plan.length())), chosen.name(), seconds);
    }
    return ExitCodes.OK;
  }

  private static String render(LinkedPlan plan, String format, JsonLdContextForm contextForm,
      ResolutionInputs.PlainTask task, String planner) {
    if (format.equals("text")) {
      return PlanText.write(plan.plan());
    }
    StringWriter w = new StringWriter();
    PlanDocuments.Header header =
        new PlanDocuments.Header(task.domain().name(), task.problem().name(), planner);
    if (format.equals("json")) {
      PlanDocuments.writeJson(plan, header, w);
    } else {
      PlanDocuments.writeJsonLd(plan, header, contextForm, w);
    }
    return w.toString();
  }
}
