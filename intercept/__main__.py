from intercept.cli import main

raise SystemExit(main())
