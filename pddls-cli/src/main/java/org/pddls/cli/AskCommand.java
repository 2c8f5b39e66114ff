package org.pddls.cli;

import java.nio.file.Path;
import java.time.Duration;
import java.util.ArrayList;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Locale;
import java.util.Map;
import java.util.Optional;
import java.util.Set;
import java.util.stream.Stream;
import org.apache.jena.graph.Node;
import org.apache.jena.graph.NodeFactory;
import org.apache.jena.graph.Triple;
import org.pddls.core.diag.Deadline;
import org.pddls.core.diag.Diagnostic;
import org.pddls.core.diag.ErrorHandler;
import org.pddls.core.diag.InputException;
import org.pddls.core.model.Atom;
import org.pddls.core.model.Domain;
import org.pddls.core.model.Formula;
import org.pddls.core.model.Not;
import org.pddls.core.model.ObjectName;
import org.pddls.core.model.PddlDocument;
import org.pddls.core.model.PddlNames;
import org.pddls.core.model.PredicateDeclaration;
import org.pddls.core.model.Problem;
import org.pddls.core.model.SourceSpan;
import org.pddls.core.model.Term;
import org.pddls.core.model.TypedName;
import org.pddls.core.parser.ParserSettings;
import org.pddls.core.parser.PddlParser;
import org.pddls.jena.context.LinkedNames;
import org.pddls.jena.context.SymbolKind;
import org.pddls.reasoning.KnowledgeReasoner;
import org.pddls.reasoning.PddlTriples;
import org.pddls.reasoning.ReasoningRequest;
import org.pddls.reasoning.ReasoningResult;
import org.pddls.reasoning.ReasoningSettings;
import org.pddls.reasoning.cp.CpException;
import org.pddls.reasoning.cp.EstablishedFact;
import org.pddls.reasoning.kb.KnowledgeBase;
import org.pddls.reasoning.owl.Entailment;
import org.pddls.reasoning.owl.ReasoningTimeoutException;
import org.pddls.reasoning.pipeline.Provenance;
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

  @Mixin ContextOptions contextOptions = new ContextOptions();

  @Parameters(arity = "1..*", paramLabel = "LITERAL", description = "Ground literals, e.g. \"(on a b)\" or \"(not (on a b))\".")
  List<String> literals = new ArrayList<>();

  /** A literal asked about: its triple (unary, binary) or its predicate IRI and arguments (other arities). */
  private record Question(String text, boolean negated, String predicate, List<Node> arguments, Triple triple) {}

  @Override
  protected int run(Reporter reporter) {
    Deadline deadline = Deadline.after(timeout);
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

    List<Question> questions = new ArrayList<>();
    for (int i = 0; i < literals.size(); i++) {
      Question q = question(i, domain, problem, names, reporter);
      if (q != null) {
        questions.add(q);
      }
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
  private List<String> reason(List<Question> questions, Domain domain, Problem problem, LinkedNames names,
      Duration timeout, Deadline deadline, Reporter cli) {
    ErrorHandler reporter = new TimeoutReports(cli, "--timeout", timeout);
    KnowledgeBase kb = contextOptions.knowledge(kbFiles, deadline, reporter);
    KnowledgeReasoner reasoner = KnowledgeReasoner.builder().knowledge(kb)
        .settings(ReasoningSettings.builder().bounds(timeout, deadline).build())
        .build(reporter);
    ReasoningRequest.Builder request = ReasoningRequest.builder();
    if (domain != null && problem != null) {
      request.problem(domain, problem, names, problemFile.toString());
    } else if (domain != null) {
      request.domain(domain, names);
    }
    // Only the individuals and predicates asked matter to the OWL steps (with rules, the knowledge's
    // reasoner materializes everything for them first: a rule may need any inferred fact).
    request.focus(individualsAsked(questions, problem, domain, names), propertiesAsked(questions));
    ReasoningResult result = reasoner.reason(request.build(), reporter);
    // Answers are printed only once all are known: a timeout half-way prints none.
    List<String> answers = new ArrayList<>();
    for (Question q : questions) {
      answers.add(answer(q, result));
    }
    return answers;
  }

  /**
   * The individuals HermiT materializes for: the literals' arguments, plus the problem's objects and the
   * domain's constants when a problem is given. Never every named individual of the knowledge, so the
   * object property assertions among them are decided pair by pair (see the owl package).
   */
  private static Set<String> individualsAsked(List<Question> questions, Problem problem, Domain domain,
      LinkedNames names) {
    Set<String> iris = new LinkedHashSet<>();
    questions.forEach(q -> q.arguments().forEach(a -> iris.add(a.getURI())));
    if (problem != null) {
      Stream.concat(problem.objects().stream(), domain.constants().stream())
          .forEach(o -> PddlTriples.objectIri(names, o.name()).ifPresent(iris::add));
    }
    return iris;
  }

  /** The object properties HermiT materializes: the binary predicates asked about. */
  private static Set<String> propertiesAsked(List<Question> questions) {
    Set<String> iris = new LinkedHashSet<>();
    questions.stream().filter(q -> q.arguments().size() == 2).forEach(q -> iris.add(q.predicate()));
    return iris;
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


  // --- literals -------------------------------------------------------------------------------------

  /** Parses and grounds literal {@code i}; reports and returns null when it is bad. */
  private Question question(int i, Domain domain, Problem problem, LinkedNames names, Reporter reporter) {
    String text = literals.get(i).strip();
    String where = "LITERAL " + (i + 1);
    Formula goal = parse(text, where, reporter);
    if (goal == null) {
      return null;
    }
    boolean negated = goal instanceof Not;
    Formula inner = goal instanceof Not n ? n.operand() : goal;
    if (!(inner instanceof Atom atom)) {
      reporter.error(where, "not-a-literal", "'" + text + "' is not a literal: give (p a b) or (not (p a b))", "");
      return null;
    }
    int before = reporter.errorCount();
    PredicateDeclaration declared = domain == null ? null : domain.predicates().stream()
        .filter(p -> PddlNames.same(p.name(), atom.predicate())).findFirst().orElse(null);
    if (domain == null) {
      reporter.error(where, "no-iri", "'" + atom.predicate() + "' has no IRI: no context was given",
          "give --domain (and --problem) whose :context maps the names");
      return null;
    }
    if (declared == null) {
      reporter.error(where, "unknown-name", "unknown predicate '" + atom.predicate() + "'",
          "the domain declares " + domain.predicates().stream().map(PredicateDeclaration::name).toList());
    } else if (declared.arity() != atom.arguments().size()) {
      reporter.error(where, "arity", "'" + atom.predicate() + "' takes " + declared.arity() + " argument"
          + (declared.arity() == 1 ? "" : "s") + ", " + atom.arguments().size() + " given", "");
    }
    Optional<String> predicate = names.iriOf(SymbolKind.PREDICATE, atom.predicate());
    if (declared != null && predicate.isEmpty()) {
      reporter.error(where, "no-iri", "predicate '" + atom.predicate() + "' has no IRI",
          "map it in the domain's :context");
    }
    List<Node> arguments = new ArrayList<>();
    for (Term t : atom.arguments()) {
      if (!(t instanceof ObjectName o)) {
        reporter.error(where, "not-ground", "'" + text + "' is not ground: objects only, no variables", "");
        continue;
      }
      if (problem != null && !declares(problem, domain, o.name())) {
        reporter.error(where, "unknown-name", "unknown object '" + o.name() + "'",
            "neither an object of the problem nor a constant of the domain");
        continue;
      }
      Optional<String> iri = PddlTriples.objectIri(names, o.name());
      if (iri.isEmpty()) {
        reporter.error(where, "no-iri", "object '" + o.name() + "' has no IRI", "map it in a :context");
      } else {
        arguments.add(NodeFactory.createURI(iri.get()));
      }
    }
    if (reporter.errorCount() > before) {
      return null;
    }
    Triple triple = PddlTriples.tripleOf(atom, names).orElse(null);
    return new Question(text, negated, predicate.get(), arguments, triple);
  }

  /** The core parser reads the literal as the goal of a tiny problem; positions are mapped back. */
  private static Formula parse(String text, String where, Reporter reporter) {
    String wrapped = "(define (problem pddls-ask) (:domain pddls-ask) (:init) (:goal\n" + text + "\n))";
    List<Diagnostic> seen = new ArrayList<>();
    try {
      Problem p = PddlParser.create(ParserSettings.DEFAULT).parseProblem(wrapped, where, seen::add);
      seen.forEach(d -> reporter.report(onLiteralLine(d)));
      return p.goal();
    } catch (InputException e) {
      seen.forEach(d -> reporter.report(onLiteralLine(d)));
      e.diagnostics().forEach(d -> reporter.report(onLiteralLine(d)));
      if (e.diagnostics().isEmpty() && seen.isEmpty()) {
        reporter.error(where, "literal-syntax", "cannot read '" + text + "': " + e.getMessage(), "");
      }
      return null;
    }
  }

  /** Line 2 of the wrapped text is the literal: report it as line 1 of LITERAL n. */
  private static Diagnostic onLiteralLine(Diagnostic d) {
    SourceSpan s = d.span();
    int line = s.line() >= 2 ? s.line() - 1 : s.line();
    int endLine = s.endLine() >= 2 ? s.endLine() - 1 : s.endLine();
    return new Diagnostic(d.severity(), new SourceSpan(s.file(), line, s.column(), endLine, s.endColumn()),
        d.code(), d.message(), d.hint());
  }

  private static boolean declares(Problem problem, Domain domain, String name) {
    return problem.objects().stream().map(TypedName::name).anyMatch(n -> PddlNames.same(n, name))
        || domain.constants().stream().map(TypedName::name).anyMatch(n -> PddlNames.same(n, name));
  }

  // --- answers --------------------------------------------------------------------------------------

  private static String answer(Question q, ReasoningResult result) {
    if (q.triple() == null) {
      // 0-ary and n-ary facts: only a rule can establish them, OWL has no assertion for them.
      Optional<EstablishedFact> fact = result.established(q.predicate(), q.arguments());
      return fact.map(f -> line(q, Entailment.ENTAILED, "established by rule " + f.rule().id()))
          .orElseGet(() -> line(q, Entailment.NOT_ENTAILED,
              "no rule establishes it (OWL cannot state facts of this arity)"));
    }
    Optional<Provenance> known = result.provenanceOf(q.triple());
    if (known.isPresent()) {
      return line(q, Entailment.ENTAILED, describe(known.get()));
    }
    return switch (result.entailment(q.triple())) {
      case ENTAILED -> line(q, Entailment.ENTAILED, "inferred by " + KnowledgeReasoner.OWL_REASONER);
      case CONTRADICTED -> line(q, Entailment.CONTRADICTED, "its negation is inferred by " + KnowledgeReasoner.OWL_REASONER);
      case NOT_ENTAILED -> line(q, Entailment.NOT_ENTAILED,
          "neither it nor its negation follows from the knowledge (open world: unknown, not false)");
    };
  }

  /** {@code word literal: reason}; for {@code (not X)} the word is X's turned around, the reason X's. */
  private static String line(Question q, Entailment ofAtom, String reason) {
    Entailment e = !q.negated() ? ofAtom : switch (ofAtom) {
      case ENTAILED -> Entailment.CONTRADICTED;
      case CONTRADICTED -> Entailment.ENTAILED;
      case NOT_ENTAILED -> Entailment.NOT_ENTAILED;
    };
    String word = e.name().toLowerCase(Locale.ROOT).replace('_', '-');
    return word + " " + q.text() + ": " + (q.negated() ? "the atom: " : "") + reason;
  }

  private static String describe(Provenance p) {
    if (p instanceof Provenance.Asserted a) {
      return "asserted in " + String.join(", ", a.sources());
    }
    if (p instanceof Provenance.Inferred i) {
      return "inferred by " + i.reasoner()
          + (i.round() == 0 ? "" : " after the conditional predicates (round " + i.round() + ")");
    }
    return "established by rule " + ((Provenance.Established) p).rule();
  }
}
