"""The numbers of the course protocol (../shared/benchmark/course-protocol.md), in one place."""

#: An episode that has not caught the target after this many robot moves is lost.
MOVE_LIMIT = 20000
#: With the real-time clock the target moves once per started period of planning time.
TARGET_PERIOD_SECONDS = 2.0
