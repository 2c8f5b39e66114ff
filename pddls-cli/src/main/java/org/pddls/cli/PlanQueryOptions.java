package org.pddls.cli;

import java.time.Duration;
import org.pddls.core.diag.Deadline;
import org.pddls.reasoning.owl.ReasoningTimeoutException;
import org.pddls.repository.PlanQuery;
import org.pddls.repository.PlanQueryResult;
import org.pddls.repository.SelectionReport;
import org.pddls.repository.SkillChoice;
import org.pddls.repository.SkillRepository;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Option;

/**
 * {@code --repo R [--skills all|IRI,IRI]} of {@code pddls resolve} and {@code pddls plan}: the problem answered
 * as a plan query over a skill repository instead of over {@code --domain} files.
 */
final class PlanQueryOptions {

  @Mixin RepositoryOptions repository = new RepositoryOptions();

  @Option(names = "--skills", paramLabel = "all|IRI,IRI",
      description = "With --repo: which skills join the primary domain: the relevant ones (default), all, or"
          + " those with these IRIs.")
  String skills;

  /** The plan query's result, kept for the report. */
  PlanQueryResult result;

  boolean given() {
    return repository.given();
  }

  /** Exactly one of {@code --domain} and {@code --repo}; false (reported) otherwise. */
  boolean checkSources(ResolutionInputs inputs, Reporter reporter) {
    if (given() && !inputs.domainFiles.isEmpty()) {
      reporter.error("--repo", "repo-and-domain", "give --domain files or --repo, not both",
          "add the domains to the repository (pddls repo add), or drop --repo");
      return false;
    }
    if (!given() && inputs.domainFiles.isEmpty()) {
      reporter.error("--domain", "missing-domain", "no domain given", "give --domain FILE... or --repo R");
      return false;
    }
    if (!given() && skills != null) {
      reporter.error("--skills", "skills-without-repo", "--skills selects skills of a repository", "give --repo R");
      return false;
    }
    return true;
  }

  /** Selects and resolves over the repository; null (reported) on bad input or a reasoning timeout. */
  PlanQueryResult resolve(ResolutionInputs inputs, ResolutionInputs.ParsedFiles read, Duration timeout, Deadline deadline,
      String timeoutOption, Reporter reporter) {
    try (SkillRepository repo = repository.open()) {
      result = PlanQuery.builder(repo).problem(read.problem()).knowledgeFiles(inputs.kbFiles)
          .settings(inputs.settings(timeout, deadline)).skills(SkillChoice.parse(skills)).build().run(reporter);
      return reporter.hasErrors() ? null : result;
    } catch (ReasoningTimeoutException e) {
      e.diagnostics().forEach(d -> reporter.error(timeoutOption, d.code(), d.message(),
          "raise " + timeoutOption + " (now " + Seconds.describe(timeout) + ") or simplify the knowledge"));
      return null;
    }
  }

  /** What the planner gets from a plan query: the resolution's plain PDDL and its names' IRIs. */
  ResolutionInputs.PlainTask planned(ResolutionInputs inputs, ResolutionInputs.ParsedFiles read, Duration timeout,
      Deadline deadline, String timeoutOption, Reporter reporter) {
    PlanQueryResult r = resolve(inputs, read, timeout, deadline, timeoutOption, reporter);
    return r == null ? null : new ResolutionInputs.PlainTask(r.resolution().domain(), r.resolution().problem(),
        java.util.List.of(r.resolution().names()));
  }

  /** A JSON document's text with the selection added, when there is one. */
  String withSelection(String json) {
    return result == null ? json : SelectionReport.addTo(json, result.selection());
  }

  /** The selection's summary line for stderr, or null. */
  String summary() {
    if (result == null) {
      return null;
    }
    var s = result.selection();
    return s.selected().size() + " skill" + (s.selected().size() == 1 ? "" : "s") + " selected ("
        + s.mode() + ") of " + s.considered() + " in the repository; primary domain " + s.primaryDomain().name();
  }
}
