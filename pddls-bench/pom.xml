<?xml version="1.0" encoding="UTF-8"?>
<project xmlns="http://maven.apache.org/POM/4.0.0"
         xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
         xsi:schemaLocation="http://maven.apache.org/POM/4.0.0 https://maven.apache.org/xsd/maven-4.0.0.xsd">
  <modelVersion>4.0.0</modelVersion>
  <parent>
    <groupId>org.pddls</groupId>
    <artifactId>pddls-parent</artifactId>
    <version>0.1.0-SNAPSHOT</version>
  </parent>
  <!-- A module of its own because it compares against PDDL4J, whose jar bundles log4j 2.11.0 with
       JndiLookup: that jar must never reach the product's classpath. Nothing depends on this module.
       The normal build only compiles it; the benchmark runs with -Pbench (see README.md). -->
  <artifactId>pddls-bench</artifactId>
  <name>PDDLS benchmarks</name>

  <properties>
    <pddls.skipDependencyAnalysis>true</pddls.skipDependencyAnalysis>
    <!-- Overridable on the command line: -Dbench.args="..." -Dbench.jvm="...". -->
    <bench.args>${pddls.corpus}</bench.args>
    <bench.jvm>-Xms4g -Xmx4g -XX:+UseParallelGC</bench.jvm>
    <!-- The resolve benchmark (-Pbench-resolve): -Drbench.args="..." -Drbench.jvm="...". Its cold runs use
         the CLI jar of the same pddls.target, so build pddls-cli in the same command (see README.md). -->
    <rbench.args></rbench.args>
    <rbench.jvm>-Xmx8g</rbench.jvm>
    <!-- The cold-start benchmark (-Pbench-cold): its options in -Dcbench.args="..." (see README.md). -->
    <cbench.args></cbench.args>
    <!-- The planner benchmark (-Pbench-planner): -Dpbench.args="..." -Dpbench.jvm="...". -->
    <pbench.args>${pddls.corpus}</pbench.args>
    <pbench.jvm>-Xms4g -Xmx4g -XX:+UseParallelGC</pbench.jvm>
    <!-- The repository benchmark (-Pbench-repository): -Drepobench.args="..." -Drepobench.jvm="...". -->
    <repobench.args></repobench.args>
    <repobench.jvm>-Xmx4g</repobench.jvm>
    <!-- The control-loop latency benchmark (-Pbench-control): -Dcbench.args="..." -Dcbench.jvm="...". -->
    <cbench.args></cbench.args>
    <cbench.jvm>-Xmx1g</cbench.jvm>
    <!-- The planning service benchmark (-Pbench-service): -Dsbench.args="..." -Dsbench.jvm="...". -->
    <sbench.args></sbench.args>
    <sbench.jvm>-Xmx1g</sbench.jvm>
  </properties>

  <dependencies>
    <dependency>
      <!-- The repository benchmark (-Pbench-repository): embedded TDB2 and Fuseki over loopback. -->
      <groupId>org.pddls</groupId>
      <artifactId>pddls-repository</artifactId>
    </dependency>
    <dependency>
      <groupId>org.apache.jena</groupId>
      <artifactId>jena-fuseki-main</artifactId>
    </dependency>
    <dependency>
      <groupId>org.pddls</groupId>
      <artifactId>pddls-core</artifactId>
    </dependency>
    <dependency>
      <!-- The control-loop latency benchmark measures the example's own controller. -->
      <groupId>org.pddls.examples</groupId>
      <artifactId>robot-cell</artifactId>
      <version>${project.version}</version>
    </dependency>
    <dependency>
      <!-- The resolve benchmark: the resolver warm in the library. -->
      <groupId>org.pddls</groupId>
      <artifactId>pddls-resolver</artifactId>
    </dependency>
    <dependency>
      <groupId>org.pddls</groupId>
      <artifactId>pddls-reasoning</artifactId>
    </dependency>
    <dependency>
      <groupId>org.pddls</groupId>
      <artifactId>pddls-jena</artifactId>
    </dependency>
    <dependency>
      <!-- The planning service benchmark (-Pbench-service): the server in-process, the JDK's HTTP client. -->
      <groupId>org.pddls</groupId>
      <artifactId>pddls-server</artifactId>
    </dependency>
    <dependency>
      <!-- The service benchmark's request loop and request bodies are the bounded load test's (LoadRun, Scenes). -->
      <groupId>org.pddls</groupId>
      <artifactId>pddls-server</artifactId>
      <type>test-jar</type>
    </dependency>
    <dependency>
      <!-- The planner benchmark (-Pbench-planner): the embedded planner, Fast Downward's adapter, our validator. -->
      <groupId>org.pddls</groupId>
      <artifactId>pddls-planner</artifactId>
    </dependency>
    <dependency>
      <groupId>com.github.pellierd</groupId>
      <artifactId>pddl4j</artifactId>
      <exclusions>
        <!-- The PDDL4J jar already bundles these (log4j 2.11.0, json-simple); a second copy of log4j in
             another version would mix classes of both on the class path. -->
        <exclusion>
          <groupId>org.apache.logging.log4j</groupId>
          <artifactId>*</artifactId>
        </exclusion>
        <exclusion>
          <groupId>com.googlecode.json-simple</groupId>
          <artifactId>json-simple</artifactId>
        </exclusion>
      </exclusions>
    </dependency>
    <dependency>
      <groupId>org.slf4j</groupId>
      <artifactId>slf4j-simple</artifactId>
      <scope>runtime</scope>
    </dependency>
    <dependency>
      <groupId>org.pddls</groupId>
      <artifactId>pddls-jena</artifactId>
      <type>test-jar</type>
      <scope>test</scope>
    </dependency>
    <dependency>
      <groupId>org.pddls</groupId>
      <artifactId>pddls-reasoning</artifactId>
      <type>test-jar</type>
      <scope>test</scope>
    </dependency>
    <dependency>
      <groupId>org.pddls</groupId>
      <artifactId>pddls-resolver</artifactId>
      <type>test-jar</type>
      <scope>test</scope>
    </dependency>
    <dependency>
      <groupId>org.junit.jupiter</groupId>
      <artifactId>junit-jupiter</artifactId>
      <scope>test</scope>
    </dependency>
  </dependencies>

  <profiles>
    <!-- mvn -B -q -Dpddls.target=target-sbench -pl pddls-bench -am -Pbench-service -DskipTests package
         runs ServiceBenchmark (the planning service on 127.0.0.1: warm /plan, /jobs, a 2,000-request load). -->
    <profile>
      <id>bench-service</id>
      <build>
        <plugins>
          <plugin>
            <groupId>org.codehaus.mojo</groupId>
            <artifactId>exec-maven-plugin</artifactId>
            <executions>
              <execution>
                <id>service-benchmark</id>
                <phase>package</phase>
                <goals><goal>exec</goal></goals>
                <configuration>
                  <executable>java</executable>
                  <commandlineArgs>${sbench.jvm} -Dorg.slf4j.simpleLogger.defaultLogLevel=warn -Dpddls.root=${maven.multiModuleProjectDirectory} -cp %classpath org.pddls.bench.service.ServiceBenchmark ${sbench.args}</commandlineArgs>
                </configuration>
              </execution>
            </executions>
          </plugin>
        </plugins>
      </build>
    </profile>
    <!-- mvn -B -Dpddls.target=target-bench -pl pddls-bench -am -Pbench -DskipTests package
         runs ParserBenchmark in a forked JVM with a fixed heap once the module is packaged. -->
    <profile>
      <id>bench</id>
      <build>
        <plugins>
          <plugin>
            <groupId>org.codehaus.mojo</groupId>
            <artifactId>exec-maven-plugin</artifactId>
            <executions>
              <execution>
                <id>parser-benchmark</id>
                <phase>package</phase>
                <goals><goal>exec</goal></goals>
                <configuration>
                  <executable>java</executable>
                  <commandlineArgs>${bench.jvm} -cp %classpath org.pddls.bench.ParserBenchmark ${bench.args}</commandlineArgs>
                </configuration>
              </execution>
            </executions>
          </plugin>
        </plugins>
      </build>
    </profile>
    <!-- mvn -B -q -Dpddls.target=target-bench -pl pddls-cli,pddls-bench -am -Pbench-resolve -DskipTests package
         builds the CLI jar, then runs ResolveBenchmark (cold CLI runs and the warm library) in a forked JVM. -->
    <profile>
      <id>bench-resolve</id>
      <build>
        <plugins>
          <plugin>
            <groupId>org.codehaus.mojo</groupId>
            <artifactId>exec-maven-plugin</artifactId>
            <executions>
              <execution>
                <id>resolve-benchmark</id>
                <phase>package</phase>
                <goals><goal>exec</goal></goals>
                <configuration>
                  <executable>java</executable>
                  <commandlineArgs>${rbench.jvm} -Dorg.slf4j.simpleLogger.defaultLogLevel=warn -Dpddls.root=${maven.multiModuleProjectDirectory} -cp %classpath org.pddls.bench.resolve.ResolveBenchmark --cli-jar ${maven.multiModuleProjectDirectory}/pddls-cli/${pddls.target}/pddls-cli.jar --launcher ${maven.multiModuleProjectDirectory}/pddls-cli/${pddls.target}/pddls ${rbench.args}</commandlineArgs>
                </configuration>
              </execution>
            </executions>
          </plugin>
        </plugins>
      </build>
    </profile>
    <!-- mvn -B -q -Dpddls.target=target-bench -pl pddls-cli,pddls-bench -am -Pbench-cold -DskipTests package
         -Dcbench.args="..." builds the CLI jar and its launcher, then runs ColdStartBenchmark (cold
         pddls resolve on JDK 25 and 17 against IBM's pddlsc) in a forked JVM. -->
    <profile>
      <id>bench-cold</id>
      <build>
        <plugins>
          <plugin>
            <groupId>org.codehaus.mojo</groupId>
            <artifactId>exec-maven-plugin</artifactId>
            <executions>
              <execution>
                <id>cold-start-benchmark</id>
                <phase>package</phase>
                <goals><goal>exec</goal></goals>
                <configuration>
                  <executable>java</executable>
                  <commandlineArgs>-Xmx1g -Dorg.slf4j.simpleLogger.defaultLogLevel=warn -Dpddls.root=${maven.multiModuleProjectDirectory} -cp %classpath org.pddls.bench.cold.ColdStartBenchmark --cli-jar ${maven.multiModuleProjectDirectory}/pddls-cli/${pddls.target}/pddls-cli.jar ${cbench.args}</commandlineArgs>
                </configuration>
              </execution>
            </executions>
          </plugin>
        </plugins>
      </build>
    </profile>
    <!-- mvn -B -q -Dpddls.target=target-pbench -pl pddls-bench -am -Pbench-planner -DskipTests package
         runs PlannerBenchmark (embedded planner vs Fast Downward lama-first, VAL on every plan) in a forked JVM. -->
    <profile>
      <id>bench-planner</id>
      <build>
        <plugins>
          <plugin>
            <groupId>org.codehaus.mojo</groupId>
            <artifactId>exec-maven-plugin</artifactId>
            <executions>
              <execution>
                <id>planner-benchmark</id>
                <phase>package</phase>
                <goals><goal>exec</goal></goals>
                <configuration>
                  <executable>java</executable>
                  <commandlineArgs>${pbench.jvm} -Dorg.slf4j.simpleLogger.defaultLogLevel=warn -cp %classpath org.pddls.bench.planner.PlannerBenchmark ${pbench.args}</commandlineArgs>
                </configuration>
              </execution>
            </executions>
          </plugin>
        </plugins>
      </build>
    </profile>
    <!-- mvn -B -q -Dpddls.target=target-cbench -pl pddls-bench -am -Pbench-control -DskipTests -Dpddls.skipIts=true package
         runs ControlLoopLatency (the robot-cell example's controller, 1,000 cycles) in a forked JVM. -->
    <profile>
      <id>bench-control</id>
      <build>
        <plugins>
          <plugin>
            <groupId>org.codehaus.mojo</groupId>
            <artifactId>exec-maven-plugin</artifactId>
            <executions>
              <execution>
                <id>control-loop-latency</id>
                <phase>package</phase>
                <goals><goal>exec</goal></goals>
                <configuration>
                  <executable>java</executable>
                  <commandlineArgs>${cbench.jvm} -Dorg.slf4j.simpleLogger.defaultLogLevel=warn -Dpddls.root=${maven.multiModuleProjectDirectory} -cp %classpath org.pddls.bench.control.ControlLoopLatency ${cbench.args}</commandlineArgs>
                </configuration>
              </execution>
            </executions>
          </plugin>
        </plugins>
      </build>
    </profile>
    <!-- mvn -B -q -Dpddls.target=target-rbench -pl pddls-cli,pddls-bench -am -Pbench-repository -DskipTests package
         runs RepositoryBenchmark (add throughput embedded and Fuseki, selection warm and cold, plan query; cold
         plan queries through the launcher of the pddls-cli jar built in the same run). -->
    <profile>
      <id>bench-repository</id>
      <build>
        <plugins>
          <plugin>
            <groupId>org.codehaus.mojo</groupId>
            <artifactId>exec-maven-plugin</artifactId>
            <executions>
              <execution>
                <id>repository-benchmark</id>
                <phase>package</phase>
                <goals><goal>exec</goal></goals>
                <configuration>
                  <executable>java</executable>
                  <commandlineArgs>${repobench.jvm} -Dorg.slf4j.simpleLogger.defaultLogLevel=warn -Dpddls.root=${maven.multiModuleProjectDirectory} -Dpddls.target=${pddls.target} -cp %classpath org.pddls.bench.repository.RepositoryBenchmark ${repobench.args}</commandlineArgs>
                </configuration>
              </execution>
            </executions>
          </plugin>
        </plugins>
      </build>
    </profile>
  </profiles>
</project>
