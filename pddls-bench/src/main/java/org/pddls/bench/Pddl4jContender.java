package org.pddls.bench;

import fr.uga.pddl4j.parser.ErrorManager;
import fr.uga.pddl4j.parser.Message;
import fr.uga.pddl4j.parser.Parser;
import java.util.Set;

/**
 * PDDL4J 3.8.3's parser: {@code Parser.parse(domainFile, problemFile)} lexes, parses and checks both files in
 * one call (its checks: domain name, declared objects, types of init facts, goal, constraints, metric).
 * A fresh {@link Parser} per call, as a user would make one per input.
 */
public final class Pddl4jContender implements ParserContender {

  public Pddl4jContender() {
    Pddl4jLogging.silence();
  }

  @Override
  public String name() {
    return "pddl4j-3.8.3";
  }

  @Override
  public Object parse(BenchCase c) throws Exception {
    Parser parser = new Parser();
    parser.parse(c.domain().toFile(), c.problem().toFile());
    ErrorManager errors = parser.getErrorManager();
    if (!errors.isEmpty()) {
      failOn(errors.getMessages(Message.Type.LEXICAL_ERROR));
      failOn(errors.getMessages(Message.Type.PARSER_ERROR));
    }
    if (parser.getProblem() == null) {
      throw new IllegalStateException("PDDL4J returned no problem (error logged, not reported)");
    }
    return parser;
  }

  @Override
  public long initAtoms(Object result) {
    return ((Parser) result).getProblem().getInit().size();
  }

  private static void failOn(Set<Message> messages) {
    if (!messages.isEmpty()) {
      throw new IllegalStateException(messages.size() + " error(s), first: " + messages.iterator().next());
    }
  }
}
