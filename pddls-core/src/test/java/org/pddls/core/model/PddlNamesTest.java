package org.pddls.core.model;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.util.List;
import org.antlr.v4.runtime.CharStreams;
import org.antlr.v4.runtime.Token;
import org.antlr.v4.runtime.atn.ATN;
import org.junit.jupiter.api.Test;
import org.pddls.core.parser.antlr.PddlsGrammar;
import org.pddls.core.parser.antlr.PddlsLexer;

/** One definition of a PDDL name: the one the parser's lexer reads. */
class PddlNamesTest {

  private static final List<String> SAMPLES = List.of(
      "a", "block-1", "café", "Ünïcode", "名前", "_x", "x_1.2", "1st", "1.2.3", "p.q", "and", "at", "either",
      "x²", "ⅻ", "a-", "", "1", "12", "1.5", "3.", "-a", ".a", "?x", "a b", "a(", "a)", "a;b", "k:Item",
      "a\nb", ":action", "é-1", "é:x", "#t", "a+b", "a/b");

  @Test
  void namesOfAnyScriptAreNames() {
    for (String name : List.of("café", "名前", "block-1", "x_1.2", "1st", "_x", "and", "at")) {
      assertTrue(PddlNames.isValid(name), name);
    }
  }

  @Test
  void numbersVariablesAndPunctuationAreNotNames() {
    for (String text : List.of("", "1", "1.5", "3.", "-a", ".a", "?x", "a b", "a)", "k:Item", "a\nb", ":action")) {
      assertFalse(PddlNames.isValid(text), text);
    }
    assertFalse(PddlNames.isValid(null));
  }

  @Test
  void agreesWithTheLexerOnEverySample() {
    for (String text : SAMPLES) {
      assertEquals(lexesAsOneName(text), PddlNames.isValid(text), "'" + text + "'");
    }
  }

  @Test
  void keysIgnoreCaseInEveryScript() {
    assertEquals("block", PddlNames.key("BLOCK"));
    assertEquals("café", PddlNames.key("CAFÉ"));
    assertTrue(PddlNames.same("Truck", "tRUCK"));
    assertFalse(PddlNames.same("truck", "trucks"));
  }

  private static boolean lexesAsOneName(String text) {
    PddlsLexer lexer = new PddlsLexer(CharStreams.fromString(text));
    lexer.removeErrorListeners();
    List<? extends Token> tokens = lexer.getAllTokens();
    if (tokens.size() != 1 || tokens.get(0).getText().length() != text.length()) {
      return false;
    }
    // Word keywords are tokens of their own, and names wherever the grammar's name rule stands.
    ATN atn = PddlsGrammar._ATN;
    return atn.nextTokens(atn.ruleToStartState[PddlsGrammar.RULE_name]).contains(tokens.get(0).getType());
  }
}
