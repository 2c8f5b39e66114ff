package org.pddls.core.parser;

import java.util.List;
import net.jqwik.api.Arbitraries;
import net.jqwik.api.Arbitrary;
import net.jqwik.api.ForAll;
import net.jqwik.api.Property;
import net.jqwik.api.Provide;
import org.pddls.core.diag.SyntaxException;

/** Whatever the input, the parser returns a model or throws a SyntaxException: nothing else escapes. */
class ParserFuzzPropertiesTest {

  private static final List<String> TOKENS =
      List.of(
          "(", ")", "(", ")", "define", "domain", "problem", "(:action", ":parameters", ":precondition",
          ":effect", "(:init", "(:goal", "(:domain", "(:context", "(:types", "(:predicates", "(:functions",
          "(:durative-action", ":duration", ":condition", "and", "or", "not", "forall", "exists", "when",
          "at", "start", "end", "over", "all", "?x", "?duration", "#t", "-", "=", "<=", "+", "*", "/",
          "1", "-1", "2.50", "p", "q", "obj", "either", "increase", "assign", "undefined", "total-time",
          "uri:a/b", "<http://x>", "<http://x", "\"f.jsonld\"", "\"open", "@vocab", "; comment\n", "\n",
          "$", "\u0000", "é", "always", "within", "preference", "is-violated", "(:metric", "minimize");

  private static final String SEED =
      "(define (domain d) (:requirements :strips) (:types t) (:predicates (p ?x - t))"
          + " (:action a :parameters (?x - t) :precondition (and (p ?x) (not (= ?x ?x)))"
          + " :effect (and (not (p ?x)) (increase (total-cost) 1))))";

  @Provide
  Arbitrary<String> tokenSoup() {
    return Arbitraries.of(TOKENS).list().ofMaxSize(80).map(l -> String.join(" ", l));
  }

  @Provide
  Arbitrary<String> mutatedSeed() {
    return Arbitraries.integers()
        .between(0, SEED.length())
        .list()
        .ofMinSize(1)
        .ofMaxSize(6)
        .flatMap(
            cuts ->
                Arbitraries.of(TOKENS)
                    .list()
                    .ofSize(cuts.size())
                    .map(
                        inserts -> {
                          StringBuilder sb = new StringBuilder(SEED);
                          for (int i = 0; i < cuts.size(); i++) {
                            int at = Math.min(cuts.get(i), sb.length());
                            int end = Math.min(sb.length(), at + (i % 3));
                            sb.replace(at, end, inserts.get(i));
                          }
                          return sb.toString();
                        }));
  }

  @Property(tries = 400)
  void tokenSoupsGiveAModelOrASyntaxException(@ForAll("tokenSoup") String text) {
    parseOrSyntaxError(text);
  }

  @Property(tries = 400)
  void mutatedDomainsGiveAModelOrASyntaxException(@ForAll("mutatedSeed") String text) {
    parseOrSyntaxError(text);
  }

  @Property(tries = 200)
  void arbitraryStringsGiveAModelOrASyntaxException(@ForAll String text) {
    parseOrSyntaxError(text);
  }

  private static void parseOrSyntaxError(String text) {
    try {
      PddlParser.create().parse(text, "fuzz.pddl", d -> {});
    } catch (SyntaxException expected) {
      if (expected.errors().stream().anyMatch(d -> d.code().equals("internal-error"))) {
        throw new AssertionError("internal error on input: " + text + "\n" + expected.getMessage(), expected);
      }
    }
  }
}
