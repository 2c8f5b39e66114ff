package org.pddls.core.parser.internal;

import java.util.ArrayList;
import java.util.LinkedHashSet;
import java.util.List;
import java.util.Set;
import org.antlr.v4.runtime.Token;
import org.antlr.v4.runtime.Vocabulary;
import org.antlr.v4.runtime.misc.IntervalSet;
import org.pddls.core.parser.antlr.PddlsLexer;

/**
 * Turns ANTLR's set of expected token types (often dozens: every keyword is also a name) into a short
 * phrase a PDDL author understands: "')', a name or a variable".
 */
final class ExpectedTokens {

  private static final Vocabulary VOCABULARY = PddlsLexer.VOCABULARY;

  private ExpectedTokens() {}

  static String describe(IntervalSet expected) {
    Set<String> parts = new LinkedHashSet<>();
    List<Integer> types = expected.toList();
    boolean names = types.contains(PddlsLexer.NAME);
    List<String> sections = new ArrayList<>();
    for (int type : types) {
      if (TokenScan.isSectionKeyword(type)) {
        sections.add(literal(type));
        continue;
      }
      String label = label(type, names);
      if (label != null) {
        parts.add(label);
      }
    }
    List<String> all = new ArrayList<>();
    if (sections.size() > 3) {
      all.add("a section keyword (" + String.join(", ", sections) + ")");
    } else {
      sections.forEach(s -> all.add("'" + s + "'"));
    }
    all.addAll(parts);
    return join(all);
  }

  private static String label(int type, boolean names) {
    switch (type) {
      case Token.EOF:
        return "end of input";
      case PddlsLexer.LP:
        return "'('";
      case PddlsLexer.RP:
        return "')'";
      case PddlsLexer.NAME:
        return "a name";
      case PddlsLexer.VARIABLE:
        return "a variable";
      case PddlsLexer.NUMBER:
        return "a number";
      case PddlsLexer.KEYWORD:
        return "a requirement such as ':strips'";
      case PddlsLexer.IRI:
      case PddlsLexer.ANGLE_IRI:
      case PddlsLexer.QUOTED:
        return "an IRI";
      case PddlsLexer.JSONLD_KEYWORD:
        return "a JSON-LD keyword such as '@vocab'";
      case PddlsLexer.EQ:
      case PddlsLexer.LT:
      case PddlsLexer.GT:
      case PddlsLexer.LE:
      case PddlsLexer.GE:
        return "a comparison ('=', '<', '>', '<=', '>=')";
      case PddlsLexer.PLUS:
      case PddlsLexer.STAR:
      case PddlsLexer.SLASH:
        return "an arithmetic operator ('+', '-', '*', '/')";
      case PddlsLexer.MINUS:
        return "'-'";
      case PddlsLexer.AND:
      case PddlsLexer.OR:
      case PddlsLexer.NOT:
      case PddlsLexer.IMPLY:
      case PddlsLexer.EXISTS:
      case PddlsLexer.FORALL:
        return names ? null : "'" + literal(type) + "'";
      case PddlsLexer.ASSIGN:
      case PddlsLexer.INCREASE:
      case PddlsLexer.DECREASE:
      case PddlsLexer.SCALE_UP:
      case PddlsLexer.SCALE_DOWN:
        return names ? null : "an update ('assign', 'increase', 'decrease', 'scale-up', 'scale-down')";
      case PddlsLexer.DURATION_VAR:
      case PddlsLexer.CONTINUOUS_TIME:
        return names ? null : "'" + literal(type) + "'";
      default:
        // Word keywords are names too: with NAME expected they add nothing.
        if (isWordKeyword(type)) {
          return names ? null : "'" + literal(type) + "'";
        }
        String literal = literal(type);
        return literal.startsWith(":") ? "'" + literal + "'" : literal;
    }
  }

  static boolean isWordKeyword(int type) {
    return type >= PddlsLexer.DEFINE && type <= PddlsLexer.UNDEFINED;
  }

  /** The text of a literal token, without ANTLR's quotes; the symbolic name for the others. */
  static String literal(int type) {
    String literal = VOCABULARY.getLiteralName(type);
    if (literal != null && literal.length() >= 2) {
      return literal.substring(1, literal.length() - 1);
    }
    return VOCABULARY.getSymbolicName(type);
  }

  private static String join(List<String> items) {
    if (items.isEmpty()) {
      return "nothing more";
    }
    if (items.size() == 1) {
      return items.get(0);
    }
    return String.join(", ", items.subList(0, items.size() - 1)) + " or " + items.get(items.size() - 1);
  }
}
