package org.pddls.core.model;

import java.lang.invoke.MethodHandle;
import java.lang.invoke.MethodHandles;
import java.lang.reflect.RecordComponent;
import java.util.ArrayDeque;
import java.util.ArrayList;
import java.util.Deque;
import java.util.List;

/**
 * Equality and hash of model records as constructs: component by component, leaving out positions
 * ({@link SourceSpan} components), which are metadata. Both walk the model with a stack of their own, so a
 * formula nested as deep as the parser accepts compares without a deep call stack.
 */
final class Structural {

  private Structural() {}

  /** The components of each model record, positions left out. */
  private static final ClassValue<MethodHandle[]> COMPONENTS = new ClassValue<>() {
    @Override
    protected MethodHandle[] computeValue(Class<?> type) {
      List<MethodHandle> handles = new ArrayList<>();
      for (RecordComponent c : type.getRecordComponents()) {
        if (c.getType() != SourceSpan.class) {
          try {
            handles.add(MethodHandles.publicLookup().unreflect(c.getAccessor()));
          } catch (IllegalAccessException e) {
            throw new IllegalStateException("model record " + type.getName() + " is not public", e);
          }
        }
      }
      return handles.toArray(MethodHandle[]::new);
    }
  };

  static boolean equal(Record self, Object other) {
    if (self == other) {
      return true;
    }
    Deque<Object> todo = new ArrayDeque<>();
    todo.push(self);
    todo.push(orNull(other));
    while (!todo.isEmpty()) {
      Object b = todo.pop();
      Object a = todo.pop();
      if (a == b) {
        continue;
      }
      if (a == NULL || b == NULL || a.getClass() != b.getClass()) {
        return false;
      }
      if (isConstruct(a)) {
        for (MethodHandle component : COMPONENTS.get(a.getClass())) {
          todo.push(orNull(get(component, a)));
          todo.push(orNull(get(component, b)));
        }
      } else if (a instanceof List<?> la && b instanceof List<?> lb) {
        if (la.size() != lb.size()) {
          return false;
        }
        for (int i = 0; i < la.size(); i++) {
          todo.push(orNull(la.get(i)));
          todo.push(orNull(lb.get(i)));
        }
      } else if (!a.equals(b)) {
        return false;
      }
    }
    return true;
  }

  static int hash(Record self) {
    int hash = 1;
    Deque<Object> todo = new ArrayDeque<>();
    todo.push(self);
    while (!todo.isEmpty()) {
      Object x = todo.pop();
      if (isConstruct(x)) {
        hash = 31 * hash + x.getClass().getName().hashCode();
        for (MethodHandle component : COMPONENTS.get(x.getClass())) {
          todo.push(orNull(get(component, x)));
        }
      } else if (x instanceof List<?> list) {
        hash = 31 * hash + list.size();
        for (Object item : list) {
          todo.push(orNull(item));
        }
      } else {
        hash = 31 * hash + (x == NULL ? 0 : x.hashCode());
      }
    }
    return hash;
  }

  /** Stands for {@code null} on the stacks, which hold no nulls. */
  private static final Object NULL = new Object();

  private static Object orNull(Object x) {
    return x == null ? NULL : x;
  }

  /** A record of the model compared by this class (the others, like {@link IriRef}, have their own). */
  private static boolean isConstruct(Object x) {
    return x instanceof Record && x.getClass().getPackage() == Structural.class.getPackage()
        && !(x instanceof IriRef) && !(x instanceof SourceSpan);
  }

  private static Object get(MethodHandle component, Object record) {
    try {
      return component.invoke(record);
    } catch (RuntimeException | Error e) {
      throw e;
    } catch (Throwable e) {
      throw new IllegalStateException(e);
    }
  }
}
