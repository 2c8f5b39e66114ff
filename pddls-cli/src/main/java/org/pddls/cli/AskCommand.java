package org.pddls.cli;

import java.nio.file.Path;
import java.time.Duration;
import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import org.pddls.core.diag.Deadline;
import org.pddls.core.diag.ErrorHandler;
import org.pddls.core.diag.InputException;
import org.pddls.core.model.Domain;
import org.pddls.core.model.PddlDocument;
import org.pddls.core.model.Problem;
import org.pddls.core.parser.ParserSettings;
import org.pddls.jena.context.LinkedNames;
import org.pddls.reasoning.KnowledgeReasoner;
import org.pddls.reasoning.ReasoningRequest;
import org.pddls.reasoning.ReasoningResult;
import org.pddls.reasoning.ReasoningSettings;
import org.pddls.reasoning.ask.LiteralQuestion;
import org.pddls.reasoning.ask.LiteralQuestions;
import org.pddls.reasoning.cp.CpException;
import org.pddls.reasoning.kb.KnowledgeBase;
import org.pddls.reasoning.owl.ReasoningTimeoutException;
import picocli.CommandLine.Command;
import picocli.CommandLine.Mixin;
import picocli.CommandLine.Option;
import picocli.CommandLine.Parameters;

/**
 * {@code pddls ask --kb FILE... [--domain FILE] [--problem FILE] LITERAL...}: runs OWL (HermiT) →
 * conditional predicates → OWL (HermiT) over the knowledge and the problem's facts, then answers each
 * ground literal with {@code entailed}, {@code not-entailed} or {@code contradicted} and the reason.
 */
@Command(
    name = "ask",
    mixinStandardHelpOptions = true,
    description = {
      "Ask what knowledge (ontologies with conditional predicates) says of ground PDDLS literals.",
      "Names map to IRIs through the contexts of --domain and --problem; the problem's objects and init"
          + " facts are asserted first (unary fact: rdf:type, binary: property assertion).",
      "The knowledge is reasoned as OWL (HermiT) -> conditional predicates (SPARQL, SHACL) -> OWL (HermiT).",
      "One line per LITERAL on stdout, its first word:",
      "  entailed      it holds in every model of the knowledge (reason: asserted in FILE, inferred by"
          + " OWL (HermiT), or established by rule RULE)",
      "  contradicted  its negation is entailed: it holds in no model",
      "  not-entailed  neither: the knowledge does not say (OPEN world: unknown, not false).",
      "A PDDL planner reads its initial state under the CLOSED world assumption: there, a not-entailed"
          + " fact is false. Only contradicted means false in both readings.",
      "Exit status: 0 every literal answered (whatever the answers), 2 bad input (unreadable or invalid"
          + " file, bad literal syntax, unknown name, name without an IRI, wrong arity, inconsistent"
          + " knowledge (the responsible axioms are printed), reasoning timeout), 1 internal error."
    },
    footerHeading = "%nExample:%n",
    footer = {
      "  pddls ask --kb stacking.ttl --domain domain.pddls --problem problem.pddls \\",
      "      \"(cannot-be-on-top-of book pyramid)\" \"(cannot-be-on-top-of book box)\""
    })
final class AskCommand extends CliCommand {

  @Option(
      names = "--kb",
      paramLabel = "FILE",
      required = true,
      split = ",",
      description = "Knowledge: Turtle, N-Triples, RDF/XML, JSON-LD, OWL functional, Manchester or"
          + " OWL/XML (repeatable, or comma-separated). Imports come from --catalog.")
  List<Path> kbFiles = new ArrayList<>();

  @Option(names = "--domain", paramLabel = "FILE", description = "The domain whose context names the predicates.")
  Path domainFile;

  @Option(
      names = "--problem",
      paramLabel = "FILE",
      description = "A problem of the domain: its context names the objects, its objects and init facts"
          + " are asserted.")
  Path problemFile;

  @Option(names = "--timeout", paramLabel = "SECONDS", defaultValue = "60", converter = Seconds.class,
      description = "The command's deadline: reading the knowledge, OWL reasoning and every rule"
          + " (default: ${DEFAULT-VALUE}).")
  Duration timeout;

  @Override
  protected Duration deadlineOption() {
    return timeout;
  }

  @Mixin ContextOptions contextOptions = new ContextOptions();

  @Parameters(arity = "1..*", paramLabel = "LITERAL", description = "Ground literals, e.g. \"(on a b)\" or \"(not (on a b))\".")
  List<String> literals = new ArrayList<>();

  @Override
  protected int run(Reporter reporter) {
    Deadline deadline = deadline();
    InputFiles input = new InputFiles(Formats.load(), ParserSettings.DEFAULT);
    Domain domain = read(input, domainFile, Domain.class, reporter);
    Problem problem = read(input, problemFile, Problem.class, reporter);
    if (problem != null && domainFile == null) {
      reporter.error("--problem", "domain-not-given", "a problem's names need its domain", "add --domain FILE");
      return ExitCodes.BAD_INPUT;
    }
    if (reporter.hasErrors()) {
      return ExitCodes.BAD_INPUT;
    }
    LinkedNames names = domain == null
        ? LinkedNames.of(Map.of())
        : problem == null
            ? contextOptions.resolver().resolve(domain, reporter)
            : contextOptions.resolver().resolve(problem, domain, reporter);

    List<LiteralQuestion> questions = new ArrayList<>();
    for (int i = 0; i < literals.size(); i++) {
      LiteralQuestions.parse(literals.get(i), "LITERAL " + (i + 1), domain, problem, names, reporter)
          .ifPresent(questions::add);
    }
    if (reporter.hasErrors()) {
      return ExitCodes.BAD_INPUT;
    }

    List<String> answers;
    try {
      answers = reason(questions, domain, problem, names, timeout, deadline, reporter);
    } catch (ReasoningTimeoutException | CpException e) {
      new TimeoutReports(reporter, "--timeout", timeout).report(e);
      return ExitCodes.BAD_INPUT;
    }
    answers.forEach(out()::println);
    return ExitCodes.OK;
  }

  /** OWL (HermiT) -> CP -> OWL (HermiT), then one answer line per question. */
  private List<String> reason(List<LiteralQuestion> questions, Domain domain, Problem problem, LinkedNames names,
      Duration timeout, Deadline deadline, Reporter cli) {
    ErrorHandler reporter = new TimeoutReports(cli, "--timeout", timeout);
    KnowledgeBase kb = contextOptions.knowledge(kbFiles, deadline, reporter);
    KnowledgeReasoner reasoner = KnowledgeReasoner.builder().knowledge(kb)
        .settings(ReasoningSettings.builder().bounds(timeout, deadline).build())
        .build(reporter);
    ReasoningRequest request = LiteralQuestions.request(questions, domain, problem, names,
        problemFile == null ? null : problemFile.toString()).build();
    ReasoningResult result = reasoner.reason(request, reporter);
    // Answers are printed only once all are known: a timeout half-way prints none.
    return questions.stream().map(q -> LiteralQuestions.answer(q, result).line()).toList();
  }

  private static <T extends PddlDocument> T read(InputFiles input, Path file, Class<T> kind, Reporter reporter) {
    if (file == null) {
      return null;
    }
    try {
      return input.read(file, kind, "check the order of --domain and --problem", reporter);
    } catch (InputException e) {
      reporter.report(e);
    }
    return null;
  }
}
