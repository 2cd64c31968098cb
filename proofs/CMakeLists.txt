# symbolic identities: filled in below
