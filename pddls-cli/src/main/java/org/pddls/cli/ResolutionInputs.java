package org.pddls.cli;

import java.nio.file.Path;
import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import org.pddls.core.check.CheckSettings;
import org.pddls.core.check.ModelChecker;
import org.pddls.core.diag.InputException;
import org.pddls.core.model.Domain;
import org.pddls.core.model.PddlDocument;
import org.pddls.core.model.Problem;
import org.pddls.core.parser.ParserSettings;
import org.pddls.jena.context.ContextResolver;
import org.pddls.jena.context.LinkedNames;
import org.pddls.reasoning.cp.CpSettings;
import org.pddls.reasoning.kb.KnowledgeBase;
import org.pddls.reasoning.kb.KnowledgeSettings;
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

  @Option(names = "--domain", paramLabel = "FILE", required = true,
      description = "A PDDLS (or PDDL) domain (repeatable: several vendors' domains merge into one).")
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
  record Read(List<Domain> domains, Problem problem) {}

  /** What a planner gets: plain PDDL, and the names' IRIs of the inputs it came from. */
  record Planned(Domain domain, Problem problem, List<LinkedNames> names) {}

  /** Reads every file, reporting all errors; null when any failed. */
  Read read(Reporter reporter) {
    InputFiles input = new InputFiles(Formats.load(), ParserSettings.DEFAULT);
    List<Domain> domains = new ArrayList<>();
    for (Path file : domainFiles) {
      Domain d = read(input, file, Domain.class, reporter);
      if (d != null) {
        domains.add(d);
      }
    }
    Problem problem = read(input, problemFile, Problem.class, reporter);
    return reporter.hasErrors() ? null : new Read(domains, problem);
  }

  KnowledgeBase knowledge(Reporter reporter) {
    if (kbFiles.isEmpty()) {
      return KnowledgeBase.empty();
    }
    KnowledgeSettings.Builder ks = KnowledgeSettings.builder();
    if (contextOptions.catalog != null) {
      ks.catalog(contextOptions.catalog);
    }
    return KnowledgeBase.builder().settings(ks.build()).addAll(kbFiles).build(reporter);
  }

  ResolverSettings settings(Duration timeout) {
    return ResolverSettings.builder()
        .importObjects(importObjects)
        .reasoner(ReasonerSettings.builder().timeout(timeout).build())
        .pipeline(PipelineSettings.builder()
            .cp(CpSettings.builder().timeout(timeout).maxResults(maxRuleResults).build()).build())
        .contexts(contextOptions.settings())
        .build();
  }

  /**
   * Resolves against the knowledge; null (errors reported) on bad input or a reasoning timeout, which is
   * reported against {@code timeoutOption}, the option that sets {@code timeout}.
   */
  Resolution resolve(Read read, Duration timeout, String timeoutOption, Reporter reporter) {
    if (maxRuleResults < 1) {
      reporter.error("--max-rule-results", "bad-max-rule-results", "--max-rule-results must be positive", "");
      return null;
    }
    try {
      KnowledgeBase kb = knowledge(reporter);
      Resolver resolver = Resolver.builder().knowledge(kb).settings(settings(timeout)).build(reporter);
      Resolution resolution = resolver.resolve(read.domains(), read.problem(), reporter);
      return reporter.hasErrors() ? null : resolution;
    } catch (ReasoningTimeoutException e) {
      e.diagnostics().forEach(d -> reporter.error(timeoutOption, d.code(), d.message(),
          "raise " + timeoutOption + " (now " + timeout.toSeconds() + " s) or simplify the knowledge"));
      return null;
    }
  }

  /**
   * The plain PDDL a planner reads. With knowledge or several domains, the resolver's output; otherwise
   * the problem as written, checked (the resolver would add nothing, and skipping it keeps plain PDDL
   * free of the reasoning stack's start-up time). Null (errors reported) on bad input. {@link
   * Planned#names()} names the output's names by IRI: the resolution's own after a resolution.
   */
  Planned toPlainPddl(Read read, Duration reasoningTimeout, Reporter reporter) {
    if (!kbFiles.isEmpty() || read.domains().size() > 1) {
      Resolution resolution = resolve(read, reasoningTimeout, "--reasoning-timeout", reporter);
      return resolution == null ? null
          : new Planned(resolution.domain(), resolution.problem(), List.of(resolution.names()));
    }
    Domain domain = read.domains().get(0);
    ModelChecker checker = ModelChecker.create(CheckSettings.LENIENT);
    checker.check(domain, reporter);
    checker.check(read.problem(), domain, reporter);
    return reporter.hasErrors() ? null : new Planned(domain, read.problem(), names(read, reporter));
  }

  /** The IRIs of the inputs' names: the problem's (with the domain it names) first, then other domains'. */
  private List<LinkedNames> names(Read read, Reporter reporter) {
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
