import sys

from glidersim.studio.launch import main

sys.exit(main())
