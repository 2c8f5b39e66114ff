package org.pddls.core.write;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.util.Locale;
import org.junit.jupiter.api.Test;
import org.pddls.core.diag.ErrorHandler;
import org.pddls.core.model.Action;
import org.pddls.core.model.Domain;
import org.pddls.core.model.Formula;
import org.pddls.core.model.Type;
import org.pddls.core.parser.PddlParser;

/** One-line text of constructs, as messages and reports quote them. */
class ConstructTextTest {

  private static Formula precondition(String formula) {
    Domain d = PddlParser.create().parseDomain(
        "(define (domain d) (:constants Home) (:action a :parameters (?x ?y) :precondition " + formula + "))",
        "d.pddl", ErrorHandler.silent());
    return ((Action) d.structures().get(0)).precondition();
  }

  @Test
  void formulasAreWrittenAsTheDocumentWriterSpellsThem() {
    assertEquals("(and (on ?x Home) (not (= ?x ?y)) (>= (fuel ?x) 2.5))",
        PddlWriter.formula(precondition("(AND (on ?x Home) (NOT (= ?x ?y)) (>= (fuel ?x) 2.5))")));
  }

  @Test
  void freeVariablesAndObjectsAreRenamedButBoundOnesAreNot() {
    Formula f = precondition("(and (at ?x ?y) (forall (?y - place) (road ?x ?y Home)))");
    assertEquals("(and (at truck depot) (forall (?y - place) (road truck ?y HOME)))",
        PddlWriter.formula(f, v -> v.equals("?x") ? "truck" : "depot", o -> o.toUpperCase(Locale.ROOT)));
  }

  @Test
  void typesAreWrittenWithEither() {
    assertEquals("object", PddlWriter.type(null));
    assertEquals("(either car boat)", PddlWriter.type(new Type.Either(java.util.List.of("car", "boat"))));
  }
}
