package org.pddls.reasoning.cp.internal;

import java.util.ArrayList;
import java.util.List;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import org.apache.jena.query.Query;
import org.apache.jena.query.QueryFactory;
import org.apache.jena.query.QueryParseException;
import org.apache.jena.query.Syntax;
import org.apache.jena.sparql.algebra.Algebra;
import org.apache.jena.sparql.algebra.Op;
import org.apache.jena.sparql.algebra.OpVisitorBase;
import org.apache.jena.sparql.algebra.op.OpBGP;
import org.apache.jena.sparql.algebra.op.OpGroup;
import org.apache.jena.sparql.algebra.op.OpOrder;
import org.apache.jena.sparql.algebra.op.OpTopN;
import org.apache.jena.sparql.algebra.op.OpPath;
import org.apache.jena.sparql.algebra.op.OpService;
import org.apache.jena.sparql.algebra.op.OpTriple;
import org.apache.jena.sparql.path.P_Link;
import org.apache.jena.sparql.algebra.walker.Walker;
import org.apache.jena.sparql.expr.E_Function;
import org.apache.jena.sparql.expr.ExprAggregator;
import org.apache.jena.sparql.expr.ExprFunctionN;
import org.apache.jena.sparql.expr.ExprFunctionOp;
import org.apache.jena.sparql.expr.ExprVisitorBase;
import org.apache.jena.sparql.function.scripting.ScriptFunction;
import org.apache.jena.sparql.syntax.ElementService;
import org.apache.jena.sparql.syntax.ElementVisitorBase;
import org.apache.jena.sparql.syntax.ElementWalker;
import org.apache.jena.update.UpdateFactory;
import org.pddls.reasoning.internal.RecentValues;
import org.pddls.reasoning.kb.internal.NestingDepth;

/**
 * Parses a rule's SPARQL text and refuses what a rule must not do: update, describe, call remote services,
 * script functions or {@code java:} extension functions. Nothing is executed here; an UPDATE is only parsed, to say what it is.
 */
public final class SparqlCheck {

  /**
   * A parsed, allowed query, or the reason it is refused (a code and a message). {@code withoutDistinct}: for
   * a SELECT DISTINCT without LIMIT or OFFSET, the same query without DISTINCT (the runner makes the rows
   * distinct as they stream in), else null. Shared between runs: neither query may be changed.
   */
  /** A query to run, or why not; {@code line}, {@code column}: where in the text a syntax error is (0: none). */
  record Outcome(Query query, Query withoutDistinct, String code, String message, String hint, int line, int column) {
    boolean ok() {
      return query != null;
    }
  }

  private static final int REMEMBERED = 64;
  // The outcomes of the last texts checked: a warm resolver evaluates the same rules on every call, and
  // parsing, compiling and walking IBM's query was a sixth of a warm resolution of the paper's pegs and
  // holes. A pure function of (text, rule name), so answers from memory are the answers.
  private static final RecentValues<List<String>, Outcome> RECENT = new RecentValues<>(REMEMBERED);

  private static final Pattern POSITION = Pattern.compile("\\s*at line (\\d+), column (\\d+)\\.?");
  // ARQ's own checks (an undeclared prefix) start their message with the position instead.
  private static final Pattern LEADING_POSITION = Pattern.compile("^Line (\\d+), column (\\d+):\\s*");

  private SparqlCheck() {}

  static Outcome check(String text, String ruleName) {
    return RECENT.get(List.of(text, ruleName), key -> checkNow(text, ruleName));
  }

  private static Outcome checkNow(String text, String ruleName) {
    String tooDeep = tooDeep(text);
    if (tooDeep != null) {
      return refused(Codes.SPARQL_SYNTAX, ruleName + ": " + tooDeep,
          "flatten the query; lines and columns count from the start of the literal");
    }
    Query query;
    try {
      query = QueryFactory.create(text, Syntax.syntaxSPARQL_11);
    } catch (QueryParseException e) {
      if (parsesAsUpdate(text)) {
        return refused(Codes.UPDATE_REFUSED,
            ruleName + " is a SPARQL Update: refused, rules are read-only and nothing was changed",
            "write a SELECT (one variable per argument), ASK or CONSTRUCT query");
      }
      // JavaCC's message names the offending token's position; the exception's fields may be the previous one.
      String detail = firstLine(e.getMessage());
      int line = e.getLine();
      int column = e.getColumn();
      Matcher m = POSITION.matcher(detail);
      if (!m.find()) {
        m = LEADING_POSITION.matcher(detail);
        m = m.find() ? m : null;
      }
      if (m != null) {
        line = Integer.parseInt(m.group(1));
        column = Integer.parseInt(m.group(2));
        detail = (detail.substring(0, m.start()) + detail.substring(m.end())).strip();
      }
      if (line < 1) {
        return refused(Codes.SPARQL_SYNTAX,
            ruleName + ": SPARQL syntax error in the query" + (detail.isEmpty() ? "" : ": " + detail),
            "check the query's syntax");
      }
      return new Outcome(null, null, Codes.SPARQL_SYNTAX,
          ruleName + ": SPARQL syntax error at line " + line + ", column " + column + " of the query: "
              + detail,
          "lines and columns count from the start of the literal", line, column);
    } catch (RuntimeException e) {
      return refused(Codes.SPARQL_SYNTAX, ruleName + ": bad SPARQL query: " + firstLine(e.getMessage()), "");
    }
    if (!(query.isSelectType() || query.isAskType() || query.isConstructType())) {
      return refused(Codes.FORM_REFUSED,
          ruleName + " is a " + query.queryType() + " query: only SELECT, ASK and CONSTRUCT establish facts", "");
    }
    Calls found = calls(query);
    List<String> services = found.services();
    List<String> scripts = found.scripts();
    List<String> javaCalls = found.javaCalls();
    if (!services.isEmpty()) {
      return refusedAt(text, services.get(0), Codes.SERVICE_REFUSED,
          ruleName + " calls SERVICE " + services.get(0) + ": federated queries are refused",
          "rules run over the local knowledge base only");
    }
    if (!scripts.isEmpty()) {
      return refusedAt(text, scripts.get(0), Codes.SCRIPT_REFUSED,
          ruleName + " calls the script function <" + scripts.get(0) + ">: script functions are refused", "");
    }
    if (!javaCalls.isEmpty()) {
      return refusedAt(text, javaCalls.get(0), Codes.JAVA_REFUSED,
          ruleName + " calls <" + javaCalls.get(0) + ">: java: extension functions load classes by name and"
              + " are refused", "use the SPARQL 1.1 built-in functions");
    }
    Query withoutDistinct = null;
    if (query.isSelectType() && query.isDistinct() && !query.hasLimit() && !query.hasOffset()) {
      withoutDistinct = query.cloneQuery();
      withoutDistinct.setDistinct(false);
      withoutDistinct.getResultVars();
    }
    // Fixes the result variables now (ARQ computes them on first use), so that runs that share the query
    // only read it.
    query.getResultVars();
    return new Outcome(query, withoutDistinct, "", "", "", 0, 0);
  }

  private static String name(org.apache.jena.graph.Node n) {
    return n.isURI() ? "<" + n.getURI() + ">" : n.toString();
  }

  /** What a query calls beyond the local data: SERVICE endpoints, script functions, java: functions. */
  public record Calls(List<String> services, List<String> scripts, List<String> javaCalls) {
    public boolean none() {
      return services.isEmpty() && scripts.isEmpty() && javaCalls.isEmpty();
    }
  }

  /** Every SERVICE, script function and java: function or property function the query names, anywhere. */
  public static Calls calls(Query query) {
    List<String> services = new ArrayList<>();
    List<String> scripts = new ArrayList<>();
    List<String> javaCalls = new ArrayList<>();
    if (query.getQueryPattern() == null) {
      return new Calls(List.of(), List.of(), List.of());
    }
    ElementWalker.walk(query.getQueryPattern(), new ElementVisitorBase() {
      @Override
      public void visit(ElementService el) {
        services.add(name(el.getServiceNode()));
      }
    });
    OpVisitorBase[] ops = new OpVisitorBase[1];
    ExprVisitorBase calls = new ExprVisitorBase() {
      // EXISTS in ORDER BY or GROUP BY: its pattern, walked as the query's.
      @Override
      public void visit(ExprFunctionOp f) {
        if (f.getGraphPattern() != null && ops[0] != null) {
          Walker.walk(f.getGraphPattern(), ops[0], this);
        }
      }

      @Override
      public void visit(ExprFunctionN f) {
        if (f instanceof E_Function fn && fn.getFunctionIRI() != null) {
          if (ScriptFunction.isScriptFunction(fn.getFunctionIRI())) {
            scripts.add(fn.getFunctionIRI());
          } else if (isJava(fn.getFunctionIRI())) {
            javaCalls.add(fn.getFunctionIRI());
          }
        }
      }
    };
    // The algebra walk also reaches EXISTS patterns and the expressions of FILTER, BIND and SELECT; those of
    // ORDER BY, GROUP BY and aggregates (of the query and of every subquery) are walked here, since the
    // walker does not visit them.
    Op op = Algebra.compile(query);
    ops[0] = new OpVisitorBase() {
      @Override
      public void visit(OpService s) {
        services.add(name(s.getService()));
      }

      // ARQ loads a property function named <java:CLASS> by class name.
      @Override
      public void visit(OpBGP bgp) {
        bgp.getPattern().forEach(t -> addIfJava(t.getPredicate(), javaCalls));
      }

      @Override
      public void visit(OpTriple triple) {
        addIfJava(triple.getTriple().getPredicate(), javaCalls);
      }

      @Override
      public void visit(OpPath path) {
        org.apache.jena.sparql.path.Path p = path.getTriplePath().getPath();
        if (p instanceof P_Link link) {
          addIfJava(link.getNode(), javaCalls);
        } else if (p.toString().toLowerCase(java.util.Locale.ROOT).contains("<java:")) {
          javaCalls.add(p.toString());
        }
      }

      @Override
      public void visit(OpOrder order) {
        order.getConditions().forEach(c -> Walker.walk(c.getExpression(), calls));
      }

      @Override
      public void visit(OpTopN top) {
        top.getConditions().forEach(c -> Walker.walk(c.getExpression(), calls));
      }

      @Override
      public void visit(OpGroup group) {
        group.getGroupVars().getExprs().values().forEach(e -> Walker.walk(e, calls));
        for (ExprAggregator agg : group.getAggregators()) {
          if (agg.getAggregator().getExprList() != null) {
            agg.getAggregator().getExprList().forEach(e -> Walker.walk(e, calls));
          }
        }
      }
    };
    Walker.walk(op, ops[0], calls);
    return new Calls(List.copyOf(services), List.copyOf(scripts), List.copyOf(javaCalls));
  }

  /**
   * "the query nests deeper than N levels at line L, column C: refused before parsing", or null: ARQ parses
   * by recursion, and its parser turns a stack overflow into an error with no message or position.
   */
  public static String tooDeep(String text) {
    int at = NestingDepth.sparql(text);
    if (at < 0) {
      return null;
    }
    int[] position = NestingDepth.lineAndColumn(text, at);
    return "the query nests deeper than " + NestingDepth.MAX_DEPTH + " levels at line " + position[0] + ", column "
        + position[1] + ": refused before parsing";
  }

  /** Whether ARQ would load a class for this function or property IRI. */
  static boolean isJava(String iri) {
    return iri.regionMatches(true, 0, "java:", 0, 5);
  }

  private static void addIfJava(org.apache.jena.graph.Node n, List<String> into) {
    if (n.isURI() && isJava(n.getURI())) {
      into.add(n.getURI());
    }
  }

  private static boolean parsesAsUpdate(String text) {
    try {
      UpdateFactory.create(text);
      return true;
    } catch (RuntimeException e) {
      return false;
    }
  }

  private static Outcome refused(String code, String message, String hint) {
    return new Outcome(null, null, code, message, hint, 0, 0);
  }

  /**
   * Refused at where the query writes {@code iri}: in full ({@code <java:...>}), else the IRI of the PREFIX it
   * is written with ({@code j:strlen} after {@code PREFIX j: <java:...>}); nowhere when neither is found.
   */
  private static Outcome refusedAt(String text, String iri, String code, String message, String hint) {
    String bare = iri.startsWith("<") && iri.endsWith(">") ? iri.substring(1, iri.length() - 1) : iri;
    int at = text.indexOf("<" + bare + ">");
    for (int cut = bare.length() - 1; at < 0 && cut > 0; cut--) {
      if (":/#.".indexOf(bare.charAt(cut)) >= 0) {
        at = text.indexOf("<" + bare.substring(0, cut + 1) + ">");
      }
    }
    if (at < 0) {
      return refused(code, message, hint);
    }
    int[] position = NestingDepth.lineAndColumn(text, at);
    return new Outcome(null, null, code, message, hint, position[0], position[1]);
  }

  static String firstLine(String s) {
    if (s == null) {
      return "";
    }
    int nl = s.indexOf('\n');
    return nl < 0 ? s : s.substring(0, nl);
  }
}
