package org.pddls.reasoning.ask;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.ArrayList;
import java.util.List;
import java.util.Map;
import java.util.Optional;
import org.junit.jupiter.api.Test;
import org.pddls.core.diag.Diagnostic;
import org.pddls.core.diag.ErrorHandler;
import org.pddls.core.model.Domain;
import org.pddls.core.model.Problem;
import org.pddls.core.parser.ParserSettings;
import org.pddls.core.parser.PddlParser;
import org.pddls.jena.context.LinkedNames;
import org.pddls.jena.context.NameKey;
import org.pddls.jena.context.SymbolKind;
import org.pddls.reasoning.KnowledgeReasoner;
import org.pddls.reasoning.ReasoningResult;
import org.pddls.reasoning.kb.KnowledgeBase;
import org.pddls.reasoning.kb.KnowledgeFormat;
import org.pddls.reasoning.owl.Entailment;

/** Literals parsed and grounded at their source, and answered with the reasons pddls ask prints. */
class LiteralQuestionsTest {

  private static final String KB = """
      @prefix : <urn:ex:> . @prefix owl: <http://www.w3.org/2002/07/owl#> .
      :Cat a owl:Class ; owl:disjointWith :Dog . :Dog a owl:Class .
      :tom a owl:NamedIndividual , :Cat . :rex a owl:NamedIndividual .
      """;

  private static final PddlParser PARSER = PddlParser.create(ParserSettings.DEFAULT);
  private static final Domain DOMAIN = PARSER.parseDomain("(define (domain d) (:constants tom rex)"
      + " (:predicates (cat ?x) (dog ?x)))", "d.pddl", ErrorHandler.silent());
  private static final LinkedNames NAMES = LinkedNames.of(Map.of(
      new NameKey(SymbolKind.PREDICATE, "cat"), "urn:ex:Cat",
      new NameKey(SymbolKind.PREDICATE, "dog"), "urn:ex:Dog",
      new NameKey(SymbolKind.OBJECT, "tom"), "urn:ex:tom",
      new NameKey(SymbolKind.OBJECT, "rex"), "urn:ex:rex"), null);

  private static Optional<LiteralQuestion> parse(String literal, Problem problem, List<Diagnostic> seen) {
    return LiteralQuestions.parse(literal, "LITERAL 1", DOMAIN, problem, NAMES, seen::add);
  }

  @Test
  void answersWithTheWordAndTheReason() {
    List<LiteralQuestion> questions = new ArrayList<>();
    for (String l : List.of("(cat tom)", "(dog tom)", "(dog rex)", "(not (dog tom))")) {
      parse(l, null, new ArrayList<>()).ifPresent(questions::add);
    }
    assertEquals(4, questions.size());
    KnowledgeReasoner reasoner = KnowledgeReasoner.builder()
        .knowledge(KnowledgeBase.builder().add("kb.ttl", KB, KnowledgeFormat.TURTLE, null)
            .build(ErrorHandler.silent())).build(ErrorHandler.silent());
    ReasoningResult result = reasoner.reason(
        LiteralQuestions.request(questions, DOMAIN, null, NAMES, null).build(), ErrorHandler.silent());
    List<LiteralAnswer> answers = questions.stream().map(q -> LiteralQuestions.answer(q, result)).toList();
    assertEquals("entailed (cat tom): asserted in kb.ttl", answers.get(0).line());
    assertEquals(Entailment.CONTRADICTED, answers.get(1).entailment());
    assertEquals("not-entailed", answers.get(2).word());
    assertEquals(Entailment.ENTAILED, answers.get(3).entailment());
    assertTrue(answers.get(3).reason().startsWith("the atom: "), answers.get(3).reason());
  }

  @Test
  void badLiteralsAreReportedAtTheirSourceWithTheCommandsCodes() {
    Problem problem = PARSER.parseProblem("(define (problem p) (:domain d) (:objects) (:init) (:goal (cat tom)))",
        "p.pddl", ErrorHandler.silent());
    for (String[] c : new String[][] {{"(bird tom)", "unknown-name"}, {"(cat tom rex)", "arity"},
        {"(cat ?x)", "not-ground"}, {"(and (cat tom) (dog rex))", "not-a-literal"},
        {"(cat felix)", "unknown-name"}}) {
      List<Diagnostic> seen = new ArrayList<>();
      assertTrue(parse(c[0], problem, seen).isEmpty(), c[0]);
      assertTrue(seen.stream().anyMatch(d -> d.code().equals(c[1]) && d.span().file().equals("LITERAL 1")),
          () -> c[0] + " " + seen);
    }
    List<Diagnostic> syntax = new ArrayList<>();
    assertTrue(parse("(cat tom", problem, syntax).isEmpty());
    assertTrue(!syntax.isEmpty() && syntax.stream().allMatch(d -> d.span().file().equals("LITERAL 1")),
        syntax::toString);
    List<Diagnostic> none = new ArrayList<>();
    assertTrue(LiteralQuestions.parse("(cat tom)", "LITERAL 1", null, null, NAMES, none::add).isEmpty());
    assertEquals("no-iri", none.get(0).code());
  }
}
