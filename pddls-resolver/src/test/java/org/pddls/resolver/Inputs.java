package org.pddls.resolver;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import org.pddls.core.check.CheckSettings;
import org.pddls.core.check.ModelChecker;
import org.pddls.core.diag.Diagnostic;
import org.pddls.core.diag.ErrorHandler;
import org.pddls.core.diag.Severity;
import org.pddls.core.model.Atom;
import org.pddls.core.model.Domain;
import org.pddls.core.model.Problem;
import org.pddls.core.model.Term;
import org.pddls.core.parser.PddlParser;
import org.pddls.core.write.PddlWriter;
import org.pddls.core.write.WriterSettings;
import org.pddls.reasoning.kb.KnowledgeBase;
import org.pddls.reasoning.kb.KnowledgeFormat;

/** Test inputs: files of the repository and IBM's implementation, inline PDDLS and Turtle; the output's check. */
public final class Inputs {
  private Inputs() {}

  public static Path root() {
    String fixtures = System.getProperty("pddls.fixtures");
    Path p = fixtures != null ? Path.of(fixtures).resolve("../../..") : Path.of("..");
    return p.toAbsolutePath().normalize();
  }

  public static Path scenario(String name, String file) {
    return root().resolve("src/test/resources/scenarios").resolve(name).resolve(file);
  }

  public static Path example(String name) {
    return root().resolve("ontologies/examples").resolve(name);
  }

  public static Domain domain(Path file) {
    return PddlParser.create().parseDomain(file, ErrorHandler.silent());
  }

  public static Problem problem(Path file) {
    return PddlParser.create().parseProblem(file, ErrorHandler.silent());
  }

  public static Domain domain(String name, String text) {
    return PddlParser.create().parseDomain(text, name, ErrorHandler.silent());
  }

  public static Problem problem(String name, String text) {
    return PddlParser.create().parseProblem(text, name, ErrorHandler.silent());
  }

  public static KnowledgeBase kb(Path... files) {
    return KnowledgeBase.builder().addAll(List.of(files)).build(ErrorHandler.silent());
  }

  public static KnowledgeBase turtle(String text) {
    return KnowledgeBase.builder().add("inline.ttl", text, KnowledgeFormat.TURTLE, null).build(ErrorHandler.silent());
  }

  public static Resolver resolver(KnowledgeBase kb) {
    return Resolver.builder().knowledge(kb).build(ErrorHandler.silent());
  }

  /** {@code (p a b)} of each added fact. */
  public static List<String> added(Resolution r) {
    return r.addedFacts().stream().map(f -> text(f.atom())).toList();
  }

  public static String text(Atom a) {
    StringBuilder sb = new StringBuilder("(").append(a.predicate());
    for (Term t : a.arguments()) {
      sb.append(' ').append(t instanceof org.pddls.core.model.ObjectName o ? o.name() : t.toString());
    }
    return sb.append(')').toString();
  }

  /**
   * The output is plain PDDL that the core checker accepts without errors, and that parses back to the same
   * model after writing.
   */
  public static void assertPlainAndValid(Resolution r) throws Exception {
    List<Diagnostic> seen = new ArrayList<>();
    ModelChecker checker = ModelChecker.create(CheckSettings.LENIENT);
    checker.check(r.domain(), seen::add);
    checker.check(r.problem(), r.domain(), seen::add);
    assertEquals(List.of(), seen.stream().filter(d -> d.severity() != Severity.WARNING).toList());
    assertEquals(null, r.domain().context());
    assertEquals(null, r.problem().context());
    assertEquals(false, r.domain().requirements().contains(":semantics"));
    PddlWriter w = PddlWriter.create(WriterSettings.PLAIN_PDDL);
    Path dir = Files.createTempDirectory("pddls-resolver");
    Path d = Files.writeString(dir.resolve("domain.pddl"), w.write(r.domain()));
    Path p = Files.writeString(dir.resolve("problem.pddl"), w.write(r.problem()));
    assertEquals(r.domain(), domain(d));
    assertEquals(r.problem(), problem(p));
  }
}
