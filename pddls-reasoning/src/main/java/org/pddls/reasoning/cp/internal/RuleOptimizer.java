package org.pddls.reasoning.cp.internal;

import java.util.Map;
import java.util.concurrent.ConcurrentHashMap;
import org.apache.jena.graph.Node;
import org.apache.jena.sparql.algebra.Op;
import org.apache.jena.sparql.algebra.TransformCopy;
import org.apache.jena.sparql.algebra.Transformer;
import org.apache.jena.sparql.algebra.op.OpBGP;
import org.apache.jena.sparql.algebra.optimize.Optimize;
import org.apache.jena.sparql.algebra.optimize.Rewrite;
import org.apache.jena.sparql.algebra.optimize.RewriteFactory;
import org.apache.jena.sparql.engine.binding.Binding;
import org.apache.jena.sparql.engine.optimizer.reorder.ReorderLib;
import org.apache.jena.sparql.expr.Expr;
import org.apache.jena.sparql.expr.ExprTransformCopy;
import org.apache.jena.sparql.expr.ExprVar;
import org.apache.jena.sparql.expr.NodeValue;
import org.apache.jena.sparql.function.FunctionEnv;
import org.apache.jena.sparql.util.Context;
import org.pddls.reasoning.internal.RecentValues;

/**
 * ARQ's standard optimizer for rule queries, with two changes that keep every answer and cut the time of
 * rules like IBM's {@code insertable} query (at the scaled pegs and holes, N = 1000):
 * <ul>
 *   <li>Basic graph patterns are put in ARQ's own fixed-weight order (the order its stage generator applies at
 *       execution) <em>before</em> filters are placed. ARQ places a filter right after the triple that binds
 *       its last variable, in the order written, which splits the pattern there: IBM's query binds both
 *       sizes before joining the holes' section shape, so {@code FILTER (?hole_size >= ?pillar_size)} ran on
 *       every pillar × hole pair (10⁶) and the shape join came after. In join order the shape comes first and
 *       the filter sees the 3·10⁵ same-shape pairs. A pattern's order never changes its solutions (only their
 *       order, which SPARQL leaves open without ORDER BY).
 *   <li>Variables in filter expressions remember the value of the literal last bound to them: ARQ turns the
 *       bound node into a {@code NodeValue} for every row, re-validating and re-parsing the lexical form
 *       (an {@code xsd:decimal} through Xerces), which was a third of the query's time. A node's value is a
 *       pure function of the node, so a small per-variable cache gives the same answers.
 * </ul>
 * Set in a query execution's context under {@code ARQConstants.sysOptimizerFactory}.
 */
final class RuleOptimizer implements RewriteFactory {

  static final RuleOptimizer INSTANCE = new RuleOptimizer();

  private RuleOptimizer() {}

  /** How many rewritten queries are kept (a knowledge base has a few dozen rules at most). */
  private static final int KEPT = 256;

  /**
   * Rewritten algebra by the algebra ARQ compiled from the query (structural equality): a warm resolver runs
   * the same rules on every call, and rewriting a rule's algebra cost as much as running it on a small scene.
   * The rewriting depends on the algebra only, and the rewritten ops are immutable but for the remembered
   * values, which are safe to share (see {@link RememberingVar}).
   */
  private static final RecentValues<Op, Op> REWRITTEN = new RecentValues<>(KEPT);

  @Override
  public Rewrite create(Context context) {
    return op -> REWRITTEN.get(op, compiled -> {
      Rewrite standard = Optimize.stdOptimizationFactory.create(context);
      Op ordered = Transformer.transform(new JoinOrder(), compiled);
      return Transformer.transform(new TransformCopy(), new RememberingVars(), standard.rewrite(ordered));
    });
  }

  private static final class JoinOrder extends TransformCopy {
    @Override
    public Op transform(OpBGP bgp) {
      return bgp.getPattern().size() < 2 ? bgp : new OpBGP(ReorderLib.fixed().reorder(bgp.getPattern()));
    }
  }

  private static final class RememberingVars extends ExprTransformCopy {
    @Override
    public Expr transform(ExprVar var) {
      return var instanceof RememberingVar ? var : new RememberingVar(var);
    }
  }

  /**
   * An {@link ExprVar} whose literal values are computed once per node (a few thousand at most). Kept
   * rewritten queries share it between calls and threads: the map is concurrent, and a value computed twice
   * is the same value.
   */
  private static final class RememberingVar extends ExprVar {
    private static final int MAX = 4096;
    private final Map<Node, NodeValue> values = new ConcurrentHashMap<>();

    RememberingVar(ExprVar var) {
      super(var.asVar());
    }

    @Override
    public NodeValue eval(Binding binding, FunctionEnv env) {
      Node n = binding.get(varNode);
      if (n == null || !n.isLiteral()) {
        return super.eval(binding, env);
      }
      NodeValue v = values.get(n);
      if (v == null) {
        v = super.eval(binding, env);
        if (values.size() >= MAX) {
          values.clear();
        }
        values.put(n, v);
      }
      return v;
    }
  }
}
