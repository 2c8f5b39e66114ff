package org.pddls.planner.internal.search;

import java.util.List;
import org.pddls.planner.internal.task.GroundAxiom;
import org.pddls.planner.internal.task.NumericCondition;

/**
 * Derives the facts of the axioms in a state, as Fast Downward's axiom evaluator does: every derived
 * fact is cleared, then layer by layer, lowest first, each layer is closed under its axioms. Within a
 * layer an axiom waits on a counter of its body's facts derived in the same layer; the rest of its body
 * (facts of the task, facts of lower layers, negations, numeric conditions) is complete when the layer
 * starts and is tested once. Negation is negation as failure: a lower layer's fact not derived is false.
 *
 * <p>Linear in the size of the axioms per state. Scratch arrays are allocated once: one instance serves
 * one search thread.
 */
final class AxiomEvaluator {

  private final int axiomCount;
  private final long[] derivedMask;
  /** The axioms of layer {@code l} are {@code layerStart[l] .. layerStart[l + 1] - 1}. */
  private final int[] layerStart;
  private final int[] head;
  private final int[][] fixedPositive;
  private final int[][] negative;
  private final NumericCondition[][] numeric;
  /** Per axiom, how many of its body's facts are derived in its own layer. */
  private final int[] ownLayerCount;
  /** Per fact, the axioms of its own layer whose body requires it: {@code watch[watchStart[f] ..]}. */
  private final int[] watchStart;
  private final int[] watch;

  private final int[] counter;
  private final int[] queue;

  AxiomEvaluator(List<GroundAxiom> axioms, int factCount, int words) {
    axiomCount = axioms.size();
    derivedMask = new long[words];
    int[] factLayer = new int[factCount];
    java.util.Arrays.fill(factLayer, -1);
    int layers = 0;
    for (GroundAxiom axiom : axioms) {
      derivedMask[axiom.head() >>> 6] |= 1L << axiom.head();
      factLayer[axiom.head()] = axiom.layer();
      layers = Math.max(layers, axiom.layer() + 1);
    }
    layerStart = new int[layers + 1];
    head = new int[axiomCount];
    fixedPositive = new int[axiomCount][];
    negative = new int[axiomCount][];
    numeric = new NumericCondition[axiomCount][];
    ownLayerCount = new int[axiomCount];
    int[] watchCount = new int[factCount + 1];
    IntList fixed = new IntList();
    for (int a = 0; a < axiomCount; a++) {
      GroundAxiom axiom = axioms.get(a);
      layerStart[axiom.layer() + 1] = a + 1;
      head[a] = axiom.head();
      fixed.clear();
      for (int f : axiom.condition().positive()) {
        if (factLayer[f] == axiom.layer()) {
          ownLayerCount[a]++;
          watchCount[f + 1]++;
        } else {
          fixed.add(f);
        }
      }
      fixedPositive[a] = fixed.toArray();
      negative[a] = axiom.condition().negative();
      numeric[a] = axiom.condition().numeric().toArray(CompiledTask.NO_CONDITIONS);
    }
    // Layers without axioms start where the previous one ends.
    for (int l = 1; l <= layers; l++) {
      layerStart[l] = Math.max(layerStart[l], layerStart[l - 1]);
    }
    for (int f = 0; f < factCount; f++) {
      watchCount[f + 1] += watchCount[f];
    }
    watchStart = watchCount.clone();
    watch = new int[watchStart[factCount]];
    for (int a = 0; a < axiomCount; a++) {
      for (int f : axioms.get(a).condition().positive()) {
        if (factLayer[f] == axioms.get(a).layer()) {
          watch[watchCount[f]++] = a;
        }
      }
    }
    counter = new int[axiomCount];
    queue = new int[factCount];
  }

  boolean isEmpty() {
    return axiomCount == 0;
  }

  /** Replaces the derived facts of {@code state} by those its other facts and {@code values} derive. */
  void derive(long[] state, double[] values) {
    if (axiomCount == 0) {
      return;
    }
    for (int w = 0; w < derivedMask.length; w++) {
      state[w] &= ~derivedMask[w];
    }
    for (int l = 0; l + 1 < layerStart.length; l++) {
      int tail = 0;
      for (int a = layerStart[l], end = layerStart[l + 1]; a < end; a++) {
        if (!CompiledTask.allHold(state, fixedPositive[a]) || !CompiledTask.noneHolds(state, negative[a])
            || (numeric[a].length > 0 && !CompiledTask.allHold(values, numeric[a]))) {
          counter[a] = -1;
          continue;
        }
        counter[a] = ownLayerCount[a];
        if (counter[a] == 0) {
          tail = fire(a, state, tail);
        }
      }
      for (int next = 0; next < tail; next++) {
        int f = queue[next];
        for (int i = watchStart[f], end = watchStart[f + 1]; i < end; i++) {
          int a = watch[i];
          if (counter[a] > 0 && --counter[a] == 0) {
            tail = fire(a, state, tail);
          }
        }
      }
    }
  }

  private int fire(int a, long[] state, int tail) {
    int f = head[a];
    long bit = 1L << f;
    if ((state[f >>> 6] & bit) == 0) {
      state[f >>> 6] |= bit;
      queue[tail++] = f;
    }
    return tail;
  }
}
