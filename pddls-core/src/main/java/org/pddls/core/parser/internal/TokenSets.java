package org.pddls.core.parser.internal;

import org.antlr.v4.runtime.atn.ATN;
import org.antlr.v4.runtime.misc.IntervalSet;
import org.pddls.core.parser.antlr.PddlsGrammar;

/**
 * The token types the grammar's {@code name} and {@code headName} rules accept, read from the generated
 * parser's ATN so that the token-level fast paths can never disagree with the grammar.
 */
final class TokenSets {

  private static final boolean[] NAME = firstSet(PddlsGrammar.RULE_name);
  private static final boolean[] HEAD_NAME = firstSet(PddlsGrammar.RULE_headName);

  private TokenSets() {}

  static boolean isName(int type) {
    return type >= 0 && type < NAME.length && NAME[type];
  }

  static boolean isHeadName(int type) {
    return type >= 0 && type < HEAD_NAME.length && HEAD_NAME[type];
  }

  private static boolean[] firstSet(int rule) {
    ATN atn = PddlsGrammar._ATN;
    IntervalSet set = atn.nextTokens(atn.ruleToStartState[rule]);
    boolean[] result = new boolean[atn.maxTokenType + 1];
    for (int type = 1; type <= atn.maxTokenType; type++) {
      result[type] = set.contains(type);
    }
    return result;
  }
}
