from robocalc.cli import main

raise SystemExit(main())
