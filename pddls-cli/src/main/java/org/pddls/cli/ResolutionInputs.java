package org.pddls.cli;

import java.nio.file.Path;
import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import org.pddls.core.check.CheckSettings;
import org.pddls.core.check.ModelChecker;
import org.pddls.core.diag.Deadline;
import org.pddls.core.diag.ErrorHandler;
import org.pddls.core.diag.InputException;
import org.pddls.core.model.Domain;
import org.pddls.core.model.PddlDocument;
import org.pddls.core.model.Problem;
import org.pddls.core.parser.ParserSettings;
import org.pddls.jena.context.ContextResolver;
import org.pddls.jena.context.LinkedNames;
import org.pddls.reasoning.cp.CpException;
import org.pddls.reasoning.cp.CpSettings;
import org.pddls.reasoning.kb.KnowledgeBase;
import org.pddls.reasoning.owl.ReasonerSettings;
import org.pddls.reasoning.owl.ReasoningTimeoutException;
import org.pddls.reasoning.pipeline.PipelineSettings;
import org.pddls.resolver.Resolution;
import org.pddls.resolver.Resolver;
import org.pddls.resolver.ResolverSettings;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Option;

/**
 * The inputs of a resolution, shared by {@code resolve} and {@code plan}: domains, problem, knowledge
 * and the options of the resolver, with the reading and resolving both commands do.
 */
final class ResolutionInputs {

  @Option(names = "--domain", paramLabel = "FILE",
      description = "A PDDLS (or PDDL) domain (repeatable: several vendors' domains merge into one); or --repo.")
  List<Path> domainFiles = new ArrayList<>();

  @Option(names = "--problem", paramLabel = "FILE", required = true, description = "The PDDLS (or PDDL) problem.")
  Path problemFile;

  @Option(names = "--kb", paramLabel = "FILE", split = ",",
      description = "Knowledge: Turtle, N-Triples, RDF/XML, JSON-LD, OWL functional, Manchester or OWL/XML"
          + " (repeatable, or comma-separated). Imports come from --catalog.")
  List<Path> kbFiles = new ArrayList<>();

  @Option(names = "--import-objects",
      description = "Also add the objects the knowledge knows (of a bound type) that the problem lacks.")
  boolean importObjects;

  @Option(names = "--max-rule-results", paramLabel = "N", defaultValue = "1000000",
      description = "The most facts one conditional predicate's rule may establish before the resolution"
          + " stops with an error (default: ${DEFAULT-VALUE}); a guard against runaway rules.")
  long maxRuleResults;

  @Mixin ContextOptions contextOptions = new ContextOptions();

  /** The documents as read. */
  record ParsedFiles(List<Domain> domains, Problem problem) {}

  /** What a planner gets: plain PDDL, and the names' IRIs of the inputs it came from. */
  record PlainTask(Domain domain, Problem problem, List<LinkedNames> names) {}

  /** Reads every file, reporting all errors; null when any failed. */
  ParsedFiles read(Reporter reporter) {
    InputFiles input = new InputFiles(Formats.load(), ParserSettings.DEFAULT);
    List<Domain> domains = new ArrayList<>();
    for (Path file : domainFiles) {
      Domain d = read(input, file, Domain.class, reporter);
      if (d != null) {
        domains.add(d);
      }
    }
    Problem problem = read(input, problemFile, Problem.class, reporter);
    return reporter.hasErrors() ? null : new ParsedFiles(domains, problem);
  }

  KnowledgeBase knowledge(Deadline deadline, ErrorHandler reporter) {
    return contextOptions.knowledge(kbFiles, deadline, reporter);
  }


  ResolverSettings settings(Duration timeout, Deadline deadline) {
    return ResolverSettings.builder()
        .importObjects(importObjects)
        .reasoner(ReasonerSettings.builder().timeout(timeout).deadline(deadline).build())
        .pipeline(PipelineSettings.builder()
            .cp(CpSettings.builder().timeout(timeout).deadline(deadline).maxResults(maxRuleResults).build()).build())
        .contexts(contextOptions.settings())
        .build();
  }

  /**
   * Resolves against the knowledge; null (errors reported) on bad input or a timeout, which is reported
   * against {@code timeoutOption}, the option that sets {@code timeout}. Every stage (reading the knowledge,
   * OWL reasoning, rules) ends by {@code deadline}, the whole command's.
   */
  Resolution resolve(ParsedFiles read, Duration timeout, Deadline deadline, String timeoutOption, Reporter reporter) {
    if (maxRuleResults < 1) {
      reporter.error("--max-rule-results", "bad-max-rule-results", "--max-rule-results must be positive", "");
      return null;
    }
    TimeoutReports handler = new TimeoutReports(reporter, timeoutOption, timeout);
    try {
      KnowledgeBase kb = knowledge(deadline, handler);
      Resolver resolver = Resolver.builder().knowledge(kb).settings(settings(timeout, deadline)).build(handler);
      Resolution resolution = resolver.resolve(read.domains(), read.problem(), handler);
      return reporter.hasErrors() ? null : resolution;
    } catch (ReasoningTimeoutException | CpException e) {
      handler.report(e);
      return null;
    }
  }

  /**
   * The plain PDDL a planner reads. With knowledge or several domains, the resolver's output; otherwise
   * the problem as written, checked (the resolver would add nothing, and skipping it keeps plain PDDL
   * free of the reasoning stack's start-up time). Null (errors reported) on bad input. {@link
   * PlainTask#names()} names the output's names by IRI: the resolution's own after a resolution, which ends
   * by {@code deadline}.
   */
  PlainTask toPlainPddl(ParsedFiles read, Duration reasoningTimeout, Deadline deadline, String timeoutOption,
      Reporter reporter) {
    if (!kbFiles.isEmpty() || read.domains().size() > 1) {
      Resolution resolution = resolve(read, reasoningTimeout, deadline, timeoutOption, reporter);
      return resolution == null ? null
          : new PlainTask(resolution.domain(), resolution.problem(), List.of(resolution.names()));
    }
    Domain domain = read.domains().get(0);
    ModelChecker checker = ModelChecker.create(CheckSettings.LENIENT);
    checker.check(domain, reporter);
    checker.check(read.problem(), domain, reporter);
    return reporter.hasErrors() ? null : new PlainTask(domain, read.problem(), names(read, reporter));
  }

  /** The IRIs of the inputs' names: the problem's (with the domain it names) first, then other domains'. */
  private List<LinkedNames> names(ParsedFiles read, Reporter reporter) {
    boolean linked = read.problem().context() != null
        || read.domains().stream().anyMatch(d -> d.context() != null);
    if (!linked) {
      return List.of();
    }
    ContextResolver contexts = contextOptions.resolver();
    Domain primary = read.problem().domainAmong(read.domains()).orElse(read.domains().get(0));
    List<LinkedNames> names = new ArrayList<>();
    names.add(contexts.resolve(read.problem(), primary, reporter));
    read.domains().stream().filter(d -> d != primary).forEach(d -> names.add(contexts.resolve(d, reporter)));
    return names;
  }

  private static <T extends PddlDocument> T read(InputFiles input, Path file, Class<T> kind, Reporter reporter) {
    try {
      return input.read(file, kind, kind == Domain.class
          ? "the file is not a domain: give it with --problem"
          : "the file is not a problem: give it with --domain", reporter);
    } catch (InputException e) {
      reporter.report(e);
    }
    return null;
  }

}
